// Who has acknowledged the setup: which peer hosts which agents, and whether the sim host is
// there. The coordinator and the sim host both build one from the ready notes they see, and both
// refuse the same inconsistencies: an agent hosted twice, a block outside the plan, a process
// that belongs to another run on the same domain, two sim hosts.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/membership/peer.h"

namespace corca::membership {

// A process's acknowledgement of the setup. first < 0: the sim host's.
struct ReadyNote {
  std::int32_t first = -1;
  std::int32_t count = 0;
  std::string runId;
  std::int32_t pid = 0;
};

struct HostedBlock {
  std::int32_t first = 0;
  std::int32_t count = 0;
  std::int32_t pid = 0;
  PeerId host{};
};

class Roster {
 public:
  Roster(std::size_t agents, std::string runId);

  // The refusal, one line naming the agents and pids, or nothing when the note fits (a note seen
  // again is accepted and changes nothing). A refused note leaves the roster as it was.
  std::optional<std::string> add(const ReadyNote& note, const PeerId& from);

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
  PeerId simHost_{};
};

// The sim host's refusal when the wait for ready notes ran out: "agent 1 never reported ready on
// DDS domain 7".
std::string neverReadyText(const std::vector<std::int32_t>& missing, int domain);

}  // namespace corca::membership
