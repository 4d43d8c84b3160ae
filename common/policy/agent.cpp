#include "common/policy/agent.h"

#include <algorithm>

#include "common/policy/agent_drift.h"
#include "common/policy/steering.h"

namespace corca {
namespace {

// A neighbour unheard of for this long (s) is silent, not late (docs/realtime.md, "Neighbours"):
// five cycles at the paper's dt, while a neighbour within range sends every cycle.
constexpr double kSilentAfterSeconds = 0.5;

}  // namespace

Agent::Agent(std::int32_t id, Vec2 goal, const AgentPlan& plan, Behaviour behaviour)
    : id_(id),
      goal_(std::move(goal)),
      behaviour_(behaviour),
      waypoints_(plan.waypoints.empty() ? std::vector<Vec2>{goal_} : plan.waypoints),
      corridors_(id, behaviour.dependencies ? plan : AgentPlan{}) {}

Agent::Agent(std::int32_t id, Vec2 goal, const AgentPlan& plan, Behaviour behaviour,
             int fallbackWindow)
    : Agent(id, std::move(goal), plan, behaviour) {
  if (behaviour.fallback) fallback_.controller.emplace(fallbackWindow);
}

const Params& Agent::ownParams(const StaticWorld& world) {
  if (!bodies_) return world.params;
  if (!own_) {
    const auto id = static_cast<std::size_t>(id_);
    own_ = paramsFor(world.params, id < bodies_->size()
                                       ? (*bodies_)[id]
                                       : AgentBody{world.params.radius, world.params.maxSpeed});
    fastest_ = fastestSpeed(*bodies_, world.params);
    waypoints_.setBody(own_->radius, own_->velocityRadius());
    corridors_.setMaxSpeed(own_->maxSpeed);
  }
  return *own_;
}

double Agent::combinedWith(const StaticWorld& world, const AgentState& s, double margin) const {
  const auto id = static_cast<std::size_t>(s.id);
  const double theirs = id < bodies_->size() ? (*bodies_)[id].radius : world.params.radius;
  return own_->radius + margin + theirs + margin;
}

void Agent::selectNeighbours(const StaticWorld& world, const SelfState& self,
                             const std::vector<const AgentState*>& seen) {
  const double rangeSq = world.params.observationRange * world.params.observationRange;
  std::vector<RankedNeighbour>& ranked = selected_.ranked;
  ranked.clear();
  selected_.uncertain = false;
  for (const AgentState* s : seen) {
    const double d = absSq(s->position - self.position);
    if (s->uncertainty > 0.0) {
      // An aged state (wall-clock loop): it is seen as far as its disc may have grown.
      const double reach = world.params.observationRange + s->uncertainty;
      if (d < reach * reach) ranked.push_back(RankedNeighbour{d, s});
    } else if (d < rangeSq) {
      ranked.push_back(RankedNeighbour{d, s});
    }
  }
  const auto nearerFirst = [](const RankedNeighbour& l, const RankedNeighbour& r) {
    return l.distSq != r.distSq ? l.distSq < r.distSq : l.state->id < r.state->id;
  };
  const std::size_t keep =
      std::min(ranked.size(), static_cast<std::size_t>(world.params.maxNeighbours));
  std::partial_sort(ranked.begin(), ranked.begin() + static_cast<std::ptrdiff_t>(keep),
                    ranked.end(), nearerFirst);
  ranked.resize(keep);
  selected_.discs.clear();
  selected_.states.clear();
  for (const auto& [d, s] : ranked) {
    selected_.discs.push_back(MovingDisc{s->position, s->velocity});
    selected_.states.push_back(s);
    selected_.uncertain = selected_.uncertain || s->uncertainty > 0.0;
  }
}

Neighbourhood Agent::around(const StaticWorld& world, const Vec2& position) const {
  return Neighbourhood{world,
                       id_,
                       position,
                       selected_.ranked,
                       goal_,
                       waypoints_.current(),
                       waypoints_.onFinalLeg(),
                       corridors_.corridorOfInterest(),
                       corridors_.lastPassed()};
}

CorridorTracker::Outcome Agent::trackCorridors(const StaticWorld& world, std::int64_t step,
                                               const SelfState& self, const Inbox& inbox,
                                               bool parked) {
  return corridors_.update(world, step, self.position, parked, inbox.claims, selected_.states);
}

// The -MAPF fallback (docs/fallback-protocol.md). While the agent is in a group the fallback
// sets its target; ORCA still computes the velocity, so members never run into anyone. The
// corridor tracker keeps publishing tokens (others must still see who is inside a corridor), but
// a member does not wait for them: the group's plan is conflict-free on the grid.
bool Agent::decideFallback(const StaticWorld& world, std::int64_t step, const SelfState& self,
                           const Inbox& inbox, bool parked, Decision& d) {
  FallbackController& controller = *fallback_.controller;
  waypoints_.remaining(fallback_.route);
  const FallbackSituation situation{id_,
                                    step,
                                    self.position,
                                    self.velocity.norm(),
                                    goal_,
                                    parked,
                                    &fallback_.route,
                                    &inbox.states,
                                    fallback_.waitedLastStep,
                                    corridors_.awaitingEntry()};
  const FallbackCommand cmd = controller.update(world, situation, inbox.fallback, d.fallback);
  d.stalled = controller.stalled();
  d.queueing = controller.queueing();
  d.fallbackGroup = controller.group();
  d.fallbackPhase = controller.phase();
  using Kind = FallbackCommand::Kind;
  if (cmd.kind == Kind::kFinished || cmd.kind == Kind::kReleased) {
    // Back on its own route: skip what the plan carried it past, and find the way from wherever
    // the group left it (the ORCA* variant has no repair of its own).
    if (cmd.kind == Kind::kFinished) waypoints_.skipTowards(cmd.target);
    waypoints_.update(world, self.position, true);
    d.waypoint = waypoints_.current();
    return false;
  }
  if (cmd.kind == Kind::kInactive) return false;
  if (behaviour_.dependencies) d.token = trackCorridors(world, step, self, inbox, parked).token;
  orca_.walls.clear();
  driftOrigin_.reset();
  d.mode = AgentMode::kMapf;
  d.waypoint = cmd.target;
  d.preferredVelocity = cmd.kind == Kind::kMove
                            ? towards(ownParams(world), self.position, cmd.target, true)
                            : Vec2::Zero();
  Params orca = ownParams(world);
  orca.safetyMargin = std::min(orca.safetyMargin, kFallbackSafetyMargin);
  orca.timeHorizon = std::min(orca.timeHorizon, kFallbackTimeHorizon);
  orca.timeHorizonObst = std::min(orca.wallHorizon(), kFallbackTimeHorizon);
  std::vector<double>& combinedRadii = fallback_.combinedRadii;
  combinedRadii.clear();
  const std::int32_t group = controller.group();
  for (const auto& [dist, s] : selected_.ranked) {
    const bool fellow = group >= 0 && s->fallbackGroup == group;
    // Robots of different sizes keep the sum of their radii, each with the margin it keeps.
    const double margin = fellow ? std::min(world.params.safetyMargin, kFallbackSafetyMargin)
                                 : world.params.safetyMargin;
    const double combined =
        bodies_ ? combinedWith(world, *s, margin) : memberCombinedRadius(fellow, world.params);
    combinedRadii.push_back(combined + s->uncertainty);
  }
  d.velocity = computeOrcaVelocity(MovingDisc{self.position, self.velocity}, d.preferredVelocity,
                                   selected_.discs, world.obstacles, world.grid, orca,
                                   orca_.scratch, orca_.walls, combinedRadii, self.trackable);
  return true;
}

Decision Agent::decide(const StaticWorld& world, std::int64_t step, const SelfState& self,
                       const Inbox& inbox) {
  const Params& own = ownParams(world);
  selectNeighbours(world, self, inbox.states);
  waypoints_.update(world, self.position, behaviour_.losRepair);

  Decision d;
  d.waypoint = waypoints_.current();
  const double goalTolSq = world.params.goalTolerance * world.params.goalTolerance;
  const bool parked = absSq(goal_ - self.position) < goalTolSq;
  if (fallback_.controller && decideFallback(world, step, self, inbox, parked, d)) {
    fallback_.waitedLastStep = false;
    return d;
  }

  bool wait = false;
  std::optional<Vec2> clearingTarget;
  orca_.walls.clear();
  // With every corridor of its plan behind it, its goal in none, and not back where it entered
  // the last one, the tracker has nothing left to say.
  if (behaviour_.dependencies && corridors_.hasWork(world.grid.cellAt(self.position))) {
    const CorridorTracker::Outcome outcome = trackCorridors(world, step, self, inbox, parked);
    d.token = outcome.token;
    wait = outcome.wait;
    clearingTarget = outcome.target;
    if (outcome.mouth) orca_.walls.assign(1, *outcome.mouth);
    if (wait && d.token) {
      d.waitingCorridor = d.token->corridor;
      d.waitingDirection = d.token->direction;
    }
  }

  fallback_.waitedLastStep = wait;
  if (wait) {
    if (!driftOrigin_) driftOrigin_ = self.position;
    d.mode = AgentMode::kDrift;
    d.preferredVelocity = behaviour_.drift
                              ? driftVelocity(around(world, self.position), *driftOrigin_)
                              : Vec2::Zero();
  } else if (clearingTarget) {
    // Out of its goal's corridor for a claim it is in the way of; it comes back by a claim.
    driftOrigin_.reset();
    d.waypoint = *clearingTarget;
    d.preferredVelocity = towards(own, self.position, d.waypoint, false);
    d.mode = AgentMode::kOrca;
  } else {
    driftOrigin_.reset();
    if (!goalMouth_.known) goalMouth_ = findGoalMouth(world, goal_);
    const YieldDecision yield = behaviour_.yieldAtGoal
                                    ? yieldAtGoal(around(world, self.position), goalMouth_, parked)
                                    : YieldDecision{};
    if (yield.target) d.waypoint = *yield.target;
    d.preferredVelocity = yield.velocity ? *yield.velocity
                                         : towards(own, self.position, d.waypoint,
                                                   waypoints_.onFinalLeg() && !yield.target);
    d.mode = parked ? AgentMode::kParked : AgentMode::kOrca;
  }
  std::vector<double>& combinedRadii = orca_.combinedRadii;
  combinedRadii.clear();
  bool stop = false;
  if (selected_.uncertain) {
    // Keep clear of everywhere an aged neighbour may have got to since its state. A silent
    // neighbour's disc grows at max speed, faster than the agent can leave it: once it could
    // reach the agent within a cycle, the agent stops (the neighbour, if alive, sees it stand).
    // Aged states grow at the fleet's fastest speed (the ageing rule's).
    const double step = own.maxSpeed * world.params.dt;
    const double silent = (bodies_ ? fastest_ : world.params.maxSpeed) * kSilentAfterSeconds;
    for (const AgentState* s : selected_.states) {
      const double body =
          bodies_ ? combinedWith(world, *s, own.safetyMargin) : 2.0 * world.params.velocityRadius();
      const double apart = (s->position - self.position).norm();
      if (s->uncertainty > silent && apart < body + s->uncertainty + step) stop = true;
      combinedRadii.push_back(body + s->uncertainty);
    }
  } else if (bodies_) {
    for (const AgentState* s : selected_.states)
      combinedRadii.push_back(combinedWith(world, *s, own.safetyMargin));
  }
  d.velocity = computeOrcaVelocity(MovingDisc{self.position, self.velocity}, d.preferredVelocity,
                                   selected_.discs, world.obstacles, world.grid, own, orca_.scratch,
                                   orca_.walls, combinedRadii, self.trackable);
  if (stop) d.velocity = Vec2::Zero();
  return d;
}

}  // namespace corca
