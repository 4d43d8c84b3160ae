// One agent's side of the -MAPF fallback (paper, Related Work and Experiment: ORCA*-MAPF and
// C-ORCA*-MAPF): when to start a group, joining one, the leader's single solve, executing the
// plan and giving up. Everything it learns about other agents comes from the messages delivered
// to it; everything it tells them goes out in its outbox (docs/fallback-protocol.md).
#pragma once

#include <algorithm>
#include <cstdint>
#include <optional>
#include <vector>

#include "common/fallback/plan_progress.h"
#include "common/fallback/stall_meter.h"
#include "common/protocol/fallback_messages.h"
#include "common/protocol/messages.h"
#include "common/world/static_world.h"

namespace corca {

enum class FallbackPhase : std::uint8_t {
  kNone = 0,        // normal mode
  kCollecting = 1,  // initiator: request sent, gathering joins
  kJoined = 2,      // joined a group: holding still until the plan comes
  kExecuting = 3,   // following its path of the group's plan
};

// Steps from a request to its leader's solve: hop-0 joins arrive one step after the request is
// delivered, hop-1 joins (answers to relays) one step later.
inline constexpr std::int64_t kFallbackCollectSteps = 3;
// A joiner that has heard nothing this many steps after the solve was due gives up.
inline constexpr std::int64_t kFallbackJoinGrace = 2;
// A member gives up when nobody in its group has moved on along the plan for this many steps:
// well inside the run's 1000-step stall window, so that a stuck group dissolves, re-triggers
// after the 250-step window and gets another try before the run is declared stalled.
inline constexpr std::int64_t kFallbackIdleSteps = 100;
// ORCA while executing a plan: members sit and move on cell centres 1 m apart, so the full
// safety margin and the 5.4 s horizon only make them creep and lock against each other in the
// crush the group formed in; a thin margin and a short horizon still keep the true radii apart.
// The same short horizon for walls: with 33 s an agent may approach a wall at only
// (distance - radius) / 33 m/s, and a cell centre next to a wall takes minutes to reach.
inline constexpr double kFallbackSafetyMargin = 0.05;
inline constexpr double kFallbackTimeHorizon = 1.0;
// The distance between centres a member keeps from a neighbour, as a combined ORCA radius. The
// thin margin is for fellow members only, who move by the same plan. Towards anyone else it is
// the full distance that neighbour keeps from the member too: with less, the member presses on
// while the bystander, already inside its own margin, takes half of the push and is squeezed
// into true contact with the agents behind it.
inline double memberCombinedRadius(bool fellow, const Params& world) {
  const double margin =
      fellow ? std::min(world.safetyMargin, kFallbackSafetyMargin) : world.safetyMargin;
  return 2.0 * (world.radius + margin);
}

// A plan cell counts as reached within this distance of its centre, in cells.
inline constexpr double kFallbackReach = 0.2;

// What the agent knows about itself this step.
struct FallbackSituation {
  std::int32_t id = 0;
  std::int64_t step = 0;
  Vec2 position = Vec2::Zero();
  double speed = 0.0;  // of the velocity it moved with last step
  Vec2 goal = Vec2::Zero();
  bool parked = false;
  const std::vector<Vec2>* route = nullptr;              // current waypoint first, goal last
  const std::vector<const AgentState*>* seen = nullptr;  // states delivered this step
  // Waited for a corridor last step (C-ORCA*'s dependencies): holding back by the token protocol
  // is the proactive waiting C-ORCA* is made of, not a deadlock.
  bool waiting = false;
  // Granted a corridor, not yet in it: the queue around holds back for this agent, so when it
  // stalls the queue is deadlocked, not ordered.
  bool granted = false;
};

struct FallbackCommand {
  enum class Kind {
    kInactive,  // normal mode
    kHold,      // in a group, not moving on purpose
    kMove,      // in a group: go to `target`
    kFinished,  // reached its local goal at `target` this step: back to normal mode
    kReleased,  // the group dissolved or did not form: back to normal mode
  };
  Kind kind = Kind::kInactive;
  Vec2 target = Vec2::Zero();
};

class FallbackController {
 public:
  // No progress towards the goal for kNoProgressWindows stall windows also counts as stalled.
  static constexpr int kNoProgressWindows = 4;
  explicit FallbackController(int stallWindow)
      : meter_(stallWindow, kNoProgressWindows * stallWindow) {}

  FallbackCommand update(const StaticWorld& world, const FallbackSituation& self,
                         const FallbackInbox& inbox, FallbackOutbox& out);
  // The leader's solve, due after update() returned with solvePending(): sends the plan (or the
  // release) and starts on its own path. Kept apart from update() so callers can time it.
  void solve(const StaticWorld& world, std::int64_t step, FallbackOutbox& out);
  bool solvePending() const { return solvePending_; }

  // Published in AgentState: mean speed below the threshold over a full window, in normal mode.
  bool stalled() const { return stalled_; }
  // Published in AgentState (C-ORCA*-MAPF): waiting for a corridor, or slow behind one that is.
  bool queueing() const { return queueing_; }
  FallbackPhase phase() const { return phase_; }
  // The group's initiator while in one, else -1.
  std::int32_t group() const { return phase_ == FallbackPhase::kNone ? -1 : group_.initiator; }

  // Counters for reports: solves run as leader, how many found no plan, members summed over them.
  std::int64_t solves() const { return solves_; }
  std::int64_t solveFailures() const { return solveFailures_; }
  std::int64_t solvedMembers() const { return solvedMembers_; }
  // The group this agent gave up on this step (its deadline passed before its local goal).
  const std::optional<FallbackGroupKey>& timedOut() const { return timedOut_; }

 private:
  void join(const Grid& map, const FallbackSituation& self, const FallbackRequest& request,
            FallbackOutbox& out);
  void start(const FallbackPlan& plan, std::size_t index);
  FallbackCommand release();
  FallbackCommand execute(const StaticWorld& world, const FallbackSituation& self,
                          const FallbackInbox& inbox, FallbackOutbox& out);
  void settleAbandoned(std::int64_t step, const FallbackInbox& inbox, FallbackOutbox& out);

  StallMeter meter_;
  bool stalled_ = false;
  bool parkedLastStep_ = false;
  bool parkedOnce_ = false;  // has been at its goal
  bool queueing_ = false;
  FallbackPhase phase_ = FallbackPhase::kNone;
  FallbackGroupKey group_;
  std::vector<FallbackJoin> joins_;  // as initiator, its own last
  bool solvePending_ = false;
  // A group this agent initiated and gave up for an earlier one: its joiners get a release.
  struct Abandoned {
    FallbackGroupKey group;
    std::vector<std::int32_t> joiners;
  };
  std::optional<Abandoned> abandoned_;
  PlanProgress progress_;
  std::vector<std::int32_t> partners_;  // the other members of the plan
  std::int64_t deadline_ = 0;
  std::int64_t lastAdvance_ = 0;  // last step at which any member moved on along the plan
  std::int64_t solves_ = 0, solveFailures_ = 0, solvedMembers_ = 0;
  std::optional<FallbackGroupKey> timedOut_;
};

}  // namespace corca
