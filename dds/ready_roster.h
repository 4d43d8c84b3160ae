// The DDS face of the run's roster (common/membership/roster.h): ready notes and writers' GUID
// prefixes turned into the protocol's values, its refusals turned into exceptions. The
// coordinator and the sim host both wait on it.
#pragma once

#include <atomic>
#include <cstdint>
#include <fastdds/rtps/common/GuidPrefix_t.hpp>
#include <string>
#include <vector>

#include "common/membership/id_list.h"
#include "common/membership/peer.h"
#include "common/membership/roster.h"
#include "dds/bus_flags.h"
#include "dds/participant.h"
#include "idl/corca_messages.h"

namespace corca::dds {

using membership::blockName;
using membership::idList;

membership::PeerId peerOf(const eprosima::fastrtps::rtps::GuidPrefix_t& prefix);
membership::ReadyNote noteOf(const idl::Ready& note);
// The live processes a tick announces (first agent and count; no host), in its order.
std::vector<membership::HostedBlock> layoutOf(const idl::Tick& tick);

class ReadyRoster {
 public:
  ReadyRoster(std::size_t agents, std::string runId) : roster_(agents, std::move(runId)) {}

  // Throws std::runtime_error naming the agents and pids on an inconsistency.
  void add(const idl::Ready& note, const eprosima::fastrtps::rtps::GuidPrefix_t& from);

  bool agentsComplete() const { return roster_.agentsComplete(); }
  bool simHostSeen() const { return roster_.simHostSeen(); }
  std::vector<std::int32_t> missing() const { return roster_.missing(); }
  // Sorted by first agent.
  std::vector<membership::HostedBlock> blocks() const { return roster_.blocks(); }

 private:
  membership::Roster roster_;
};

// Waits on `reader` (woken through `wakeup`) until every agent of a fleet of `agents` has a ready
// process; the blocks, sorted by first agent. Throws std::runtime_error naming the missing
// agents and the domain after flags.waitSeconds, or when `stop` is set.
std::vector<membership::HostedBlock> awaitAgents(eprosima::fastdds::dds::DataReader* reader,
                                                 Wakeup& wakeup, std::size_t agents,
                                                 const std::string& runId,
                                                 const ProcessFlags& flags,
                                                 const std::atomic<bool>& stop);

}  // namespace corca::dds
