// Who has acknowledged the setup (topic "corca/ready"): which process hosts which agents, and
// whether the sim host is there. The coordinator and the sim host both wait on it, and both
// refuse the same inconsistencies: an agent hosted twice, a block outside the plan, a process
// that belongs to another run on the same domain.
#pragma once

#include <cstdint>
#include <fastdds/rtps/common/GuidPrefix_t.hpp>
#include <string>
#include <vector>

#include "idl/corca_messages.h"

namespace corca::dds {

struct HostedBlock {
  std::int32_t first = 0;
  std::int32_t count = 0;
  std::int32_t pid = 0;
  eprosima::fastrtps::rtps::GuidPrefix_t prefix;
};

class ReadyRoster {
 public:
  ReadyRoster(std::size_t agents, std::string runId);

  // Throws std::runtime_error naming the agents and pids on an inconsistency.
  void add(const idl::Ready& note, const eprosima::fastrtps::rtps::GuidPrefix_t& from);

  bool agentsComplete() const { return covered_ == owner_.size(); }
  bool simHostSeen() const { return simHostSeen_; }
  std::vector<std::int32_t> missing() const;
  // Sorted by first agent.
  std::vector<HostedBlock> blocks() const;

 private:
  std::string runId_;
  std::vector<int> owner_;  // index into blocks_, -1: nobody yet
  std::vector<HostedBlock> blocks_;
  std::size_t covered_ = 0;
  bool simHostSeen_ = false;
  eprosima::fastrtps::rtps::GuidPrefix_t simHost_;
};

// "agent 3" or "agents 3, 7-9".
std::string idList(const std::vector<std::int32_t>& ids);
std::string blockName(std::int32_t first, std::int32_t count);

}  // namespace corca::dds
