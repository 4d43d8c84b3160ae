// The run's loss verdict on the wall clock (issue 21; docs/realtime.md, "Losses"). Lock-step
// runs decide losses step by step (run_membership.h); a wall-clock world never waits for a
// step, so it decides on time alone: a process whose participant discovery has reported gone
// (its lease ran out) and has stayed gone for `settle` more is lost, with every agent it hosts,
// for good. By then its robot has stopped (the base's command watchdog is shorter than the
// lease), which is what lets the others treat it as a static obstacle and drop its corridor
// claims. A process reported gone and back within `settle` (a lease missed under load) is not.
// Pure: peers are opaque ids, time a number.
#pragma once

#include <cstdint>
#include <vector>

#include "common/membership/liveness.h"
#include "common/membership/peer.h"
#include "common/membership/roster.h"

namespace corca::membership {

class WallMembership {
 public:
  WallMembership(std::vector<HostedBlock> blocks, Time settle);

  void peerGone(const PeerId& peer, Time now) { liveness_.gone(peer, now); }
  void peerBack(const PeerId& peer) { liveness_.back(peer); }

  // The agents lost at `now` that were not before, ascending (their processes in block order).
  std::vector<std::int32_t> poll(Time now);

  // Every agent lost so far, ascending.
  const std::vector<std::int32_t>& lost() const { return lost_; }
  bool isLost(std::int32_t agent) const;
  // The processes not lost, in block order: the layout a tick announces.
  std::vector<HostedBlock> live() const;
  // Whether every agent that is not lost is at its goal (`atGoal` by agent id), while some are
  // lost: the run can end, as arrived_except_lost.
  bool onlyLostRemain(const std::vector<bool>& atGoal) const;

 private:
  struct Entry {
    HostedBlock block;
    bool lost = false;
  };
  std::vector<Entry> blocks_;
  Time settle_;
  Liveness liveness_;
  std::vector<std::int32_t> lost_;
};

// The agents of a fleet of `agents` that no block of `layout` hosts, ascending: what an agent
// reads from a tick's layout, lock-step or wall clock (the lost are left out of it).
std::vector<std::int32_t> agentsOutside(std::size_t agents, const std::vector<HostedBlock>& layout);

}  // namespace corca::membership
