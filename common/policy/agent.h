// One agent's decision procedure (paper, Algorithm 1 lines 5-9): from its own memory, its plan
// and the messages delivered to it (neighbour states, corridor tokens), a velocity and what it
// publishes. The same object runs inside the in-process engine and inside a DDS agent process.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "common/config/behaviour.h"
#include "common/fallback/fallback_controller.h"
#include "common/orca/compute_velocity.h"
#include "common/plan/agent_body.h"
#include "common/plan/agent_plan.h"
#include "common/policy/agent_yield.h"
#include "common/policy/corridor_tracker.h"
#include "common/policy/neighbourhood.h"
#include "common/policy/waypoint_follower.h"
#include "common/protocol/claim_digest.h"
#include "common/protocol/corridor_token.h"
#include "common/protocol/fallback_messages.h"
#include "common/protocol/messages.h"
#include "common/world/static_world.h"

namespace corca {

struct SelfState {
  SelfState(Vec2 p = Vec2::Zero(), Vec2 v = Vec2::Zero(), std::span<const HalfPlane> t = {})
      : position(std::move(p)), velocity(std::move(v)), trackable(t) {}

  Vec2 position;
  Vec2 velocity;
  // The velocities its base can follow this step, as hard half-planes for ORCA; empty for a
  // holonomic base (lock-step). A differential base's set (common/kinematics, docs/realtime.md).
  std::span<const HalfPlane> trackable;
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

  // A fleet of robots of different sizes and speeds (issue 21 item 3): every agent's body, by id,
  // from the plan. The agent decides with its own radius and maximum speed and keeps the sum of
  // its and each neighbour's radius (plus both margins) from it. Never set, or unset for a fleet
  // of one kind of robot: every agent is the parameters'. Before the first decide().
  void useBodies(std::shared_ptr<const std::vector<AgentBody>> fleet) {
    bodies_ = std::move(fleet);
  }

  std::int32_t id() const { return id_; }
  const Vec2& goal() const { return goal_; }
  // The corridor it deals with next (-1: none left).
  int corridorOfInterest() const { return corridors_.corridorOfInterest(); }
  // The corridor whose tokens to deliver next step (-1: none).
  int corridorToHear() const { return corridors_.corridorToHear(); }
  const CorridorTracker& corridorTracker() const { return corridors_; }
  // Under the handshake (token_protocol handshake): its corridor handshakes, which the tracker
  // drives and the runtime wires to the bus; nullptr under the step rule.
  void useHandshakes(AgentHandshakes handshakes) {
    corridors_.useHandshakes(std::move(handshakes));
  }
  void restartHandshakes(AgentHandshakes handshakes) {
    corridors_.restartHandshakes(std::move(handshakes));
  }
  AgentHandshakes* handshakes() { return corridors_.handshakes(); }
  const AgentHandshakes* handshakes() const { return corridors_.handshakes(); }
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
  bool fallbackSolvePending() const {
    return fallback_.controller && fallback_.controller->solvePending();
  }
  void solveFallback(const StaticWorld& world, std::int64_t step, Decision& decision) {
    fallback_.controller->solve(world, step, decision.fallback);
    decision.fallbackGroup = fallback_.controller->group();
    decision.fallbackPhase = fallback_.controller->phase();
  }
  const FallbackController* fallback() const {
    return fallback_.controller ? &*fallback_.controller : nullptr;
  }

 private:
  // What it selected this step of what it heard (selectNeighbours), in the three forms its parts
  // read: the same neighbours, nearest first, in each.
  struct Selected {
    std::vector<RankedNeighbour> ranked;    // for the yield and the drift
    std::vector<MovingDisc> discs;          // for ORCA
    std::vector<const AgentState*> states;  // for the corridor tracker
    bool uncertain = false;                 // one of them has aged (AgentState::uncertainty)
  };
  // The -MAPF fallback's share (behaviour.fallback only).
  struct Fallback {
    std::optional<FallbackController> controller;
    bool waitedLastStep = false;        // it waited for a corridor: not stalled
    std::vector<Vec2> route;            // scratch: the waypoints ahead, for a join
    std::vector<double> combinedRadii;  // scratch: per neighbour, while executing a group plan
  };
  // ORCA's inputs beyond the neighbours and the map, and its scratch.
  struct Orca {
    std::vector<ObstacleSegment> walls;  // temporary walls (a corridor mouth while waiting)
    std::vector<double> combinedRadii;   // per neighbour, when some have aged
    OrcaScratch scratch;
  };

  // The parameters it decides with: the run's, or with its own body (useBodies).
  const Params& ownParams(const StaticWorld& world);
  // Its and neighbour `s`'s radii plus the margin `margin` each, under useBodies.
  double combinedWith(const StaticWorld& world, const AgentState& s, double margin) const;
  void selectNeighbours(const StaticWorld& world, const SelfState& self,
                        const std::vector<const AgentState*>& seen);
  // The read-only view the yield and the drift decide on, once the route is settled this step.
  Neighbourhood around(const StaticWorld& world, const Vec2& position) const;
  // CheckDependency on the neighbours selected this step.
  CorridorTracker::Outcome trackCorridors(const StaticWorld& world, std::int64_t step,
                                          const SelfState& self, const Inbox& inbox, bool parked);
  // The fallback's part of decide(); true when it decided the step (the agent is in a group).
  bool decideFallback(const StaticWorld& world, std::int64_t step, const SelfState& self,
                      const Inbox& inbox, bool parked, Decision& d);

  // Who it is and what it runs.
  std::int32_t id_;
  Vec2 goal_;
  Behaviour behaviour_;
  // Where its plan leads it.
  WaypointFollower waypoints_;
  CorridorTracker corridors_;
  // The drift's and the yield's own state.
  std::optional<Vec2> driftOrigin_;  // where the current wait for a corridor began
  GoalMouth goalMouth_;              // found on the first step it may yield
  Fallback fallback_;
  // Its body among the fleet's (useBodies), and what it decides with then.
  std::shared_ptr<const std::vector<AgentBody>> bodies_;
  std::optional<Params> own_;
  double fastest_ = 0.0;  // the fleet's fastest maximum speed
  // Rebuilt every step.
  Selected selected_;
  Orca orca_;
};

}  // namespace corca
