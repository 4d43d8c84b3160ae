#include "dds/ready_roster.h"

#include <algorithm>
#include <stdexcept>

namespace corca::dds {

std::string idList(const std::vector<std::int32_t>& ids) {
  std::string out;
  for (std::size_t i = 0; i < ids.size();) {
    std::size_t j = i;
    while (j + 1 < ids.size() && ids[j + 1] == ids[j] + 1) ++j;
    if (!out.empty()) out += ", ";
    out += std::to_string(ids[i]);
    if (j > i) {
      out += '-';
      out += std::to_string(ids[j]);
    }
    i = j + 1;
  }
  std::string named = ids.size() == 1 ? "agent " : "agents ";
  named += out;
  return named;
}

std::string blockName(std::int32_t first, std::int32_t count) {
  return count == 1 ? "agent " + std::to_string(first)
                    : "agents " + std::to_string(first) + "-" + std::to_string(first + count - 1);
}

ReadyRoster::ReadyRoster(std::size_t agents, std::string runId)
    : runId_(std::move(runId)), owner_(agents, -1) {}

void ReadyRoster::add(const idl::Ready& note, const eprosima::fastrtps::rtps::GuidPrefix_t& from) {
  const std::string who =
      note.first_agent() < 0 ? "a sim host" : blockName(note.first_agent(), note.agent_count());
  const std::string pid = " (pid " + std::to_string(note.pid()) + ")";
  if (note.run_id() != runId_)
    throw std::runtime_error(who + pid + " belongs to run " + note.run_id() + ", not " + runId_ +
                             ": another run shares this DDS domain");
  if (note.first_agent() < 0) {
    if (simHostSeen_ && !(simHost_ == from))
      throw std::runtime_error("two sim hosts run on this DDS domain");
    simHostSeen_ = true;
    simHost_ = from;
    return;
  }
  const std::int32_t first = note.first_agent();
  const std::int32_t count = note.agent_count();
  if (count <= 0 ||
      static_cast<std::size_t>(first) + static_cast<std::size_t>(count) > owner_.size())
    throw std::runtime_error(who + pid + " is not in the plan of " + std::to_string(owner_.size()) +
                             " agents");
  for (const HostedBlock& b : blocks_)
    if (b.prefix == from && b.first == first) return;  // the same note again
  for (std::int32_t id = first; id < first + count; ++id) {
    const int o = owner_[static_cast<std::size_t>(id)];
    if (o >= 0)
      throw std::runtime_error("agent " + std::to_string(id) + " is hosted twice (pids " +
                               std::to_string(blocks_[static_cast<std::size_t>(o)].pid) + " and " +
                               std::to_string(note.pid()) + ")");
  }
  for (std::int32_t id = first; id < first + count; ++id)
    owner_[static_cast<std::size_t>(id)] = static_cast<int>(blocks_.size());
  blocks_.push_back({first, count, note.pid(), from});
  covered_ += static_cast<std::size_t>(count);
}

std::vector<std::int32_t> ReadyRoster::missing() const {
  std::vector<std::int32_t> ids;
  for (std::size_t id = 0; id < owner_.size(); ++id)
    if (owner_[id] < 0) ids.push_back(static_cast<std::int32_t>(id));
  return ids;
}

std::vector<HostedBlock> ReadyRoster::blocks() const {
  std::vector<HostedBlock> sorted = blocks_;
  std::sort(sorted.begin(), sorted.end(),
            [](const HostedBlock& a, const HostedBlock& b) { return a.first < b.first; });
  return sorted;
}

}  // namespace corca::dds
