// The sim host's rules for who takes part in a run once it is stepping (docs/dds-runtime.md,
// "Liveness" and "Restart"): whose bundle counts, when a step is complete, who is lost, who may
// take a block back, which blocks get a ghost bundle, and the verdicts that end a run early.
//
// It is fed with values: bundles seen (block, step, sender), ready notes, peers gone and back,
// and the time as a number. It answers with what the process must do; the process reads DDS,
// keeps the bundles themselves, and carries the answers out. Each input carries no time of its
// own: a message delivered late is simply fed late, and one of an earlier step than the one being
// collected is stale whenever it comes.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "common/membership/liveness.h"
#include "common/membership/peer.h"
#include "common/membership/roster.h"
#include "common/membership/verdicts.h"

namespace corca::membership {

struct Block {
  std::int32_t first = 0;
  std::int32_t count = 0;
  PeerId host{};
  std::int32_t pid = 0;
  bool lost = false;
};

// What one poll decided, to be carried out in this order.
struct StepActions {
  // A restarted process took its block back (its agents, its new pid).
  struct Rejoin {
    std::vector<std::int32_t> ids;
    std::int32_t pid = 0;
  };
  // The step's bundle for a block that sent none: a ghost (its agents stand where they were last
  // seen, told to everyone who must hear them), or the stranger's early bundle now that the
  // stranger hosts the block.
  struct Fill {
    enum class Kind { kGhost, kStranger };
    std::int32_t first = 0;
    Kind kind = Kind::kGhost;
  };
  std::vector<Rejoin> rejoined;
  std::vector<std::int32_t> lostNow;  // sorted
  std::vector<Fill> fills;
  std::optional<Verdict> abort;
  bool complete = false;  // every block's bundle of the step is in
};

class RunMembership {
 public:
  // `blocks` as the roster had them when everyone was ready.
  RunMembership(std::vector<HostedBlock> blocks, std::string runId, Timing timing,
                bool tolerateLoss);

  void peerGone(const PeerId& peer, Time now) { liveness_.gone(peer, now); }
  void peerBack(const PeerId& peer) { liveness_.back(peer); }

  enum class Announcement {
    kRepeat,     // the block's host again, or the sim host's own note
    kForeign,    // another run's, or a block this run does not have: ignored
    kCandidate,  // a restart, or a duplicate: it takes the block once its host is gone
  };
  Announcement announce(const ReadyNote& note, const PeerId& from);

  enum class Fate {
    kStale,     // of a step already complete
    kUnknown,   // for no block of the run
    kHosted,    // from the block's host: the block's bundle of its step
    kStranger,  // from another peer: kept as the block's latest early bundle
  };
  Fate bundleSeen(std::int32_t first, std::int64_t step, const PeerId& from);

  // Starts collecting `step`'s bundles; its wait runs from `now`.
  void beginStep(std::int64_t step, Time now);
  // Decides what the bundles seen so far and the time mean for the step being collected.
  StepActions poll(Time now, bool interrupted);

  // Sorted by first agent; the hosts as they are now.
  const std::vector<Block>& blocks() const { return blocks_; }
  const std::vector<std::int32_t>& lost() const { return lost_; }
  // Once per restart of their process, sorted.
  std::vector<std::int32_t> rejoined() const;

  // With losses tolerated: whether the run is over because everyone not lost has arrived, and
  // the verdict it ends with (arrived_except_lost).
  std::optional<Verdict> onlyLostRemain(const std::vector<bool>& atGoal) const;

 private:
  Block* blockOf(std::int32_t first);
  void admitRestarts(StepActions& actions);
  void markLosses(StepActions& actions, Time now);
  bool received(std::int32_t first) const;

  std::vector<Block> blocks_;
  std::string runId_;
  Timing timing_;
  bool tolerateLoss_;
  Liveness liveness_;
  std::int64_t step_ = 0;
  Time deadline_ = 0;
  std::map<std::int64_t, std::set<std::int32_t>> received_;  // step -> blocks whose bundle is in
  std::vector<std::int32_t> lost_;
  std::vector<std::int32_t> rejoined_;
  // Restarted processes waiting to take over their block: first agent -> peer, pid.
  std::map<std::int32_t, std::pair<PeerId, std::int32_t>> restarts_;
  // The latest bundle per block from a peer that does not host it (yet): first -> peer, step.
  std::map<std::int32_t, std::pair<PeerId, std::int64_t>> strangers_;
};

}  // namespace corca::membership
