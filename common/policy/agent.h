// One agent's decision procedure (paper, Algorithm 1 lines 5-9): from its own memory, its plan
// and the messages delivered to it (neighbour states, corridor tokens), a velocity and what it
// publishes. The same object runs inside the in-process engine and inside a DDS agent process.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "common/config/behaviour.h"
#include "common/fallback/fallback_controller.h"
#include "common/orca/compute_velocity.h"
#include "common/plan/agent_plan.h"
#include "common/policy/corridor_tracker.h"
#include "common/policy/waypoint_follower.h"
#include "common/protocol/claim_digest.h"
#include "common/protocol/corridor_token.h"
#include "common/protocol/fallback_messages.h"
#include "common/protocol/messages.h"
#include "common/world/static_world.h"

namespace corca {

struct SelfState {
  Vec2 position = Vec2::Zero();
  Vec2 velocity = Vec2::Zero();
};

// What the agent hears this step.
struct Inbox {
  std::vector<const AgentState*> states;  // any order, any distance, self excluded
  const ClaimVerdicts* claims = nullptr;  // for the corridor it asked about last step
  FallbackInbox fallback;                 // -MAPF variants (docs/fallback-protocol.md)
};

struct Decision {
  Vec2 velocity = Vec2::Zero();
  Vec2 preferredVelocity = Vec2::Zero();
  Vec2 waypoint = Vec2::Zero();
  AgentMode mode = AgentMode::kOrca;
  std::optional<CorridorToken> token;
  std::int32_t waitingCorridor = -1;
  std::int8_t waitingDirection = 0;
  // -MAPF variants: the AgentState fields, the agent's fallback phase and its outgoing messages.
  bool stalled = false;
  bool queueing = false;
  std::int32_t fallbackGroup = -1;
  FallbackPhase fallbackPhase = FallbackPhase::kNone;
  FallbackOutbox fallback;
};

class Agent {
 public:
  Agent(std::int32_t id, Vec2 goal, const AgentPlan& plan, Behaviour behaviour);
  // With behaviour.fallback: the -MAPF trigger's window of `fallbackWindow` steps.
  Agent(std::int32_t id, Vec2 goal, const AgentPlan& plan, Behaviour behaviour, int fallbackWindow);

  std::int32_t id() const { return id_; }
  const Vec2& goal() const { return goal_; }
  // The corridor it deals with next (-1: none left).
  int corridorOfInterest() const { return corridors_.corridorOfInterest(); }
  // The corridor whose tokens to deliver next step (-1: none).
  int corridorToHear() const { return corridors_.corridorToHear(); }
  const CorridorTracker& corridorTracker() const { return corridors_; }
  // A restarted agent process knows its plan but not how far along it was: continue from the
  // route leg nearest to `position` instead of going back to the start, with the corridors
  // behind it done.
  void resumeAt(const StaticWorld& world, const Vec2& position) {
    waypoints_.resumeNear(position);
    if (behaviour_.dependencies) corridors_.resumeAt(world, position);
  }

  Decision decide(const StaticWorld& world, std::int64_t step, const SelfState& self,
                  const Inbox& inbox);
  // A -MAPF group leader solves its group's instance once, right after the decide() of the step
  // its joins are in (the caller may time it); the plan goes out in the same step's decision.
  bool fallbackSolvePending() const { return fallback_ && fallback_->solvePending(); }
  void solveFallback(const StaticWorld& world, std::int64_t step, Decision& decision) {
    fallback_->solve(world, step, decision.fallback);
    decision.fallbackGroup = fallback_->group();
    decision.fallbackPhase = fallback_->phase();
  }
  const FallbackController* fallback() const { return fallback_ ? &*fallback_ : nullptr; }

 private:
  void selectNeighbours(const StaticWorld& world, const SelfState& self,
                        const std::vector<const AgentState*>& seen);
  std::optional<Vec2> yieldTarget(const StaticWorld& world, const Vec2& position) const;
  Vec2 yieldPoint(const StaticWorld& world, const Vec2& position, const AgentState& s) const;
  std::optional<Vec2> offTheirLine(const StaticWorld& world, const Vec2& position,
                                   const AgentState& s) const;
  std::optional<Vec2> clearOfGoalTaker(const StaticWorld& world, const Vec2& position) const;
  // The neighbour nearer to this agent's waypoint that it must give way to there, if any.
  const AgentState* aheadAtSharedWaypoint(const StaticWorld& world, const Vec2& position) const;
  std::optional<Vec2> aheadOfEntrant(const StaticWorld& world, const Vec2& position) const;
  // Finds, once, whether the goal is at a corridor's mouth (intoMouth_).
  void noteGoalAtMouth(const StaticWorld& world);
  Vec2 towards(const StaticWorld& world, const Vec2& position, const Vec2& target,
               bool stopThere) const;
  Vec2 driftVelocity(const StaticWorld& world, const Vec2& position) const;
  // CheckDependency on the neighbours selected this step.
  CorridorTracker::Outcome trackCorridors(const StaticWorld& world, std::int64_t step,
                                          const SelfState& self, const Inbox& inbox, bool parked);
  // The fallback's part of decide(); true when it decided the step (the agent is in a group).
  bool decideFallback(const StaticWorld& world, std::int64_t step, const SelfState& self,
                      const Inbox& inbox, bool parked, Decision& d);

  std::int32_t id_;
  Vec2 goal_;
  Behaviour behaviour_;
  WaypointFollower waypoints_;
  CorridorTracker corridors_;
  std::optional<Vec2> driftOrigin_;
  std::vector<ObstacleSegment> walls_;          // temporary walls (a corridor mouth while waiting)
  std::optional<FallbackController> fallback_;  // -MAPF variants only
  std::vector<Vec2> route_;                     // scratch: the waypoints ahead
  bool waitedLastStep_ = false;                 // for the fallback: waiting for a corridor
  bool goalAtMouthKnown_ = false;               // intoMouth_ is found on the first decision
  // The goal is next to a corridor, outside it: the unit step from the goal's cell into it.
  std::optional<Vec2> intoMouth_;

  OrcaScratch scratch_;
  std::vector<std::pair<double, const AgentState*>> ranked_;  // selected neighbours, nearest first
  std::vector<MovingDisc> neighbours_;
  std::vector<double> combinedRadii_;        // per neighbour, while executing a fallback plan
  std::vector<const AgentState*> selected_;  // ranked_ without distances, for the tracker
};

}  // namespace corca
