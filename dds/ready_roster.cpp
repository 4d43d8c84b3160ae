#include "dds/ready_roster.h"

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include "dds/security.h"
#include "dds/take.h"

namespace corca::dds {

membership::PeerId peerOf(const eprosima::fastrtps::rtps::GuidPrefix_t& prefix) {
  static_assert(eprosima::fastrtps::rtps::GuidPrefix_t::size == membership::PeerId{}.size());
  membership::PeerId peer;
  std::copy(prefix.value, prefix.value + prefix.size, peer.begin());
  return peer;
}

std::vector<membership::HostedBlock> layoutOf(const idl::Tick& tick) {
  std::vector<membership::HostedBlock> layout;
  const std::size_t n = std::min(tick.process_first().size(), tick.process_count().size());
  for (std::size_t p = 0; p < n; ++p)
    layout.push_back({tick.process_first()[p], tick.process_count()[p], 0, {}});
  return layout;
}

membership::ReadyNote noteOf(const idl::Ready& note) {
  return {note.first_agent(), note.agent_count(), note.run_id(), note.pid()};
}

void ReadyRoster::add(const idl::Ready& note, const eprosima::fastrtps::rtps::GuidPrefix_t& from) {
  if (auto refusal = roster_.add(noteOf(note), peerOf(from))) throw std::runtime_error(*refusal);
}

std::vector<membership::HostedBlock> awaitAgents(eprosima::fastdds::dds::DataReader* reader,
                                                 Wakeup& wakeup, std::size_t agents,
                                                 const std::string& runId,
                                                 const ProcessFlags& flags,
                                                 const std::atomic<bool>& stop) {
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::duration<double>(flags.waitSeconds);
  ReadyRoster roster(agents, runId);
  SenderCheck senders(flags.bus);  // with --security: notes only from their block's certificate
  std::uint64_t seen = wakeup.count();
  for (;;) {
    if (stop) throw std::runtime_error("interrupted while waiting for the agents");
    for (auto& [note, info] : takeAll<idl::Ready>(reader))
      if (senders.speaksFor(writerPrefix(info), note.first_agent(), note.agent_count()))
        roster.add(note, writerPrefix(info));
    if (roster.agentsComplete()) return roster.blocks();
    if (std::chrono::steady_clock::now() > deadline)
      throw std::runtime_error(membership::neverReadyText(roster.missing(), flags.bus.domain));
    seen = wakeup.waitAfter(seen, std::chrono::milliseconds(50));
  }
}

}  // namespace corca::dds
