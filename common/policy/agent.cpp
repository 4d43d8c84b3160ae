#include "common/policy/agent.h"

#include <algorithm>

#include "common/policy/agent_geometry.h"

namespace corca {
namespace {

using agent_geometry::roomAlong;
using agent_geometry::sideOfLine;

// How far beyond a pusher's reach an agent on the move keeps a drifting one from drifting back, m.
constexpr double kDriftHoldMargin = 0.5;

// A neighbour on the move whose way leads through `corridor` (it stands in it, or its waypoint
// lies in the corridor or next to one of its ends), with `position` ahead on its line within a
// body's width. The one passing through the corridor an agent waits for must get out at the far
// mouth, where the agents waiting in the other direction stand; when they only give way once it
// is within a body of them, its ORCA sees them as a wall across the exit from the other end and
// it is pressed back into its own queue (Gap, 200 agents).
bool headsThrough(const StaticWorld& world, const AgentState& s, int corridor,
                  const Vec2& position) {
  if (corridor < 0 || s.mode == AgentMode::kParked) return false;
  const Grid& grid = world.grid;
  const CorridorMap& map = world.corridors;
  const auto nearCorridor = [&](const Vec2& p) {
    const Cell c = grid.cellAt(p);
    if (map.corridorAt(c) == corridor) return true;
    for (const CorridorEnd& end : map.corridors()[static_cast<std::size_t>(corridor)].ends)
      if (end.outside && *end.outside == c) return true;
    return false;
  };
  if (!nearCorridor(s.waypoint) && !nearCorridor(s.position)) return false;
  const double speedSq = absSq(s.preferredVelocity);
  if (speedSq <= 0.0) return false;
  const Vec2 ahead = position - s.position;
  const double along = ahead.dot(s.preferredVelocity);
  const double lateralSq = absSq(ahead) - along * along / speedSq;
  const double body = 2.0 * world.params.velocityRadius();
  return lateralSq < body * body;
}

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
  if (behaviour.fallback) fallback_.emplace(fallbackWindow);
}

void Agent::selectNeighbours(const StaticWorld& world, const SelfState& self,
                             const std::vector<const AgentState*>& seen) {
  const double rangeSq = world.params.observationRange * world.params.observationRange;
  ranked_.clear();
  for (const AgentState* s : seen) {
    const double d = absSq(s->position - self.position);
    if (d < rangeSq) ranked_.emplace_back(d, s);
  }
  const auto nearerFirst = [](const auto& l, const auto& r) {
    return l.first != r.first ? l.first < r.first : l.second->id < r.second->id;
  };
  const std::size_t keep =
      std::min(ranked_.size(), static_cast<std::size_t>(world.params.maxNeighbours));
  std::partial_sort(ranked_.begin(), ranked_.begin() + static_cast<std::ptrdiff_t>(keep),
                    ranked_.end(), nearerFirst);
  ranked_.resize(keep);
  neighbours_.clear();
  for (const auto& [d, s] : ranked_) neighbours_.push_back(MovingDisc{s->position, s->velocity});
}

Vec2 Agent::towards(const StaticWorld& world, const Vec2& position, const Vec2& target,
                    bool stopThere) const {
  const Vec2 delta = target - position;
  const double dist = delta.norm();
  if (dist <= 0.0) return Vec2::Zero();
  // Towards the goal, slow down so the step lands on it instead of overshooting.
  const double speed =
      stopThere ? std::min(world.params.maxSpeed, dist / world.params.dt) : world.params.maxSpeed;
  return delta * (speed / dist);
}

// Algorithm 5, drift mode: give way to the neighbourhood, or ease back towards where the wait
// began. The neighbour that counts is the one of largest preferred velocity among those close by,
// heading into this agent and not drifting themselves (their published preferred velocity is
// prefVORCA towards their waypoint, as in the paper). Other drifters do not count: copying them
// lets a waiting crowd reinforce its own motion and wander off as a flock. With nobody close by
// pushing, one further off that heads through the awaited corridor with this agent on its line
// counts (headsThrough).
Vec2 Agent::driftVelocity(const StaticWorld& world, const Vec2& position) const {
  if (!behaviour_.drift) return Vec2::Zero();
  const AgentState* strongest = nullptr;
  // Only agents close by and heading into this one push it; being carried off by passers-by
  // would take a waiting agent far from the corridor it waits for.
  const double pushReach = 2.0 * world.params.velocityRadius() + world.params.expansionReach;
  const double holdReach = pushReach + kDriftHoldMargin;
  bool activeNearby = false;
  const AgentState* through = nullptr;
  const int awaited = corridors_.corridorOfInterest();
  for (const auto& [d, s] : ranked_) {
    if (s->mode == AgentMode::kDrift) continue;
    if (d <= holdReach * holdReach) activeNearby = true;
    if (s->preferredVelocity.dot(position - s->position) <= 0.0) continue;
    if (d <= pushReach * pushReach) {
      if (!strongest || absSq(s->preferredVelocity) > absSq(strongest->preferredVelocity))
        strongest = s;
    } else if (!through && headsThrough(world, *s, awaited, position)) {
      through = s;
    }
  }
  if (!strongest) strongest = through;
  if (strongest) {
    // Step aside from the pusher's line at the pusher's speed. Copying its velocity, as the paper
    // does, carries waiting agents ahead of it; at a corridor mouth that walks them into the
    // barrier and jams the agent that was granted the corridor. The exception is a one-cell
    // aisle (no room on either side), where standing still blocks the only way through: there
    // the agent backs away ahead of the pusher. Not beside a single wall: a pusher going the same
    // way along it would drive the agent far from its corridor.
    const Vec2 along = strongest->preferredVelocity;
    const double speed = along.norm();
    const Vec2 side = sideOfLine(*strongest, position);
    const double body = 2.0 * world.params.velocityRadius();
    // Room is first judged where the agent stands, then from its cell's centre: an agent pressed
    // against the wall beside a corridor mouth has no room where it stands, but its cell has; it
    // steps aside towards that spot instead of backing into the mouth it must not enter.
    // Never into the awaited corridor: its mouth is a wall while the agent waits.
    const auto aside = [&](const Vec2& from, const Vec2& dir) {
      return roomAlong(world, from, dir) &&
             (awaited < 0 ||
              world.corridors.corridorAt(world.grid.cellAt(from + body * dir)) != awaited);
    };
    if (aside(position, side)) return speed * side;
    if (aside(position, -side)) return -speed * side;
    const Vec2 centre = world.grid.centre(world.grid.cellAt(position));
    for (const Vec2& dir : {side, Vec2(-side)}) {
      if (aside(centre, dir)) {
        const Vec2 to = centre + body * dir - position;
        return to * (speed / to.norm());
      }
    }
    return along;
  }
  // Back to the drift origin only with nobody on the move nearby (the paper: with no neighbour).
  // Drifting back, claimants waiting at a warehouse crossing crept up on the granted agent, whose
  // ORCA then froze it short of the crossing's centre, for good.
  if (activeNearby) return Vec2::Zero();
  return world.params.driftAlpha * towards(world, position, *driftOrigin_, true);
}

CorridorTracker::Outcome Agent::trackCorridors(const StaticWorld& world, std::int64_t step,
                                               const SelfState& self, const Inbox& inbox,
                                               bool parked) {
  selected_.clear();
  for (const auto& [dist, s] : ranked_) selected_.push_back(s);
  return corridors_.update(world, step, self.position, parked, inbox.claims, selected_);
}

// The -MAPF fallback (docs/fallback-protocol.md). While the agent is in a group the fallback
// sets its target; ORCA still computes the velocity, so members never run into anyone. The
// corridor tracker keeps publishing tokens (others must still see who is inside a corridor), but
// a member does not wait for them: the group's plan is conflict-free on the grid.
bool Agent::decideFallback(const StaticWorld& world, std::int64_t step, const SelfState& self,
                           const Inbox& inbox, bool parked, Decision& d) {
  waypoints_.remaining(route_);
  const FallbackSituation situation{
      id_,    step,    self.position, self.velocity.norm(), goal_,
      parked, &route_, &inbox.states, waitedLastStep_,      corridors_.awaitingEntry()};
  const FallbackCommand cmd = fallback_->update(world, situation, inbox.fallback, d.fallback);
  d.stalled = fallback_->stalled();
  d.queueing = fallback_->queueing();
  d.fallbackGroup = fallback_->group();
  d.fallbackPhase = fallback_->phase();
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
  walls_.clear();
  driftOrigin_.reset();
  d.mode = AgentMode::kMapf;
  d.waypoint = cmd.target;
  d.preferredVelocity =
      cmd.kind == Kind::kMove ? towards(world, self.position, cmd.target, true) : Vec2::Zero();
  Params orca = world.params;
  orca.safetyMargin = std::min(orca.safetyMargin, kFallbackSafetyMargin);
  orca.timeHorizon = std::min(orca.timeHorizon, kFallbackTimeHorizon);
  orca.timeHorizonObst = std::min(orca.wallHorizon(), kFallbackTimeHorizon);
  combinedRadii_.clear();
  const std::int32_t group = fallback_->group();
  for (const auto& [dist, s] : ranked_) {
    const bool fellow = group >= 0 && s->fallbackGroup == group;
    combinedRadii_.push_back(memberCombinedRadius(fellow, world.params));
  }
  d.velocity = computeOrcaVelocity(MovingDisc{self.position, self.velocity}, d.preferredVelocity,
                                   neighbours_, world.obstacles, world.grid, orca, scratch_, walls_,
                                   combinedRadii_);
  return true;
}

Decision Agent::decide(const StaticWorld& world, std::int64_t step, const SelfState& self,
                       const Inbox& inbox) {
  selectNeighbours(world, self, inbox.states);
  waypoints_.update(world, self.position, behaviour_.losRepair);

  Decision d;
  d.waypoint = waypoints_.current();
  const double goalTolSq = world.params.goalTolerance * world.params.goalTolerance;
  const bool parked = absSq(goal_ - self.position) < goalTolSq;
  if (fallback_ && decideFallback(world, step, self, inbox, parked, d)) {
    waitedLastStep_ = false;
    return d;
  }

  bool wait = false;
  std::optional<Vec2> clearingTarget;
  walls_.clear();
  // With every corridor of its plan behind it, its goal in none, and not back where it entered
  // the last one, the tracker has nothing left to say.
  if (behaviour_.dependencies && corridors_.hasWork(world.grid.cellAt(self.position))) {
    const CorridorTracker::Outcome outcome = trackCorridors(world, step, self, inbox, parked);
    d.token = outcome.token;
    wait = outcome.wait;
    clearingTarget = outcome.target;
    if (outcome.mouth) walls_.assign(1, *outcome.mouth);
    if (wait && d.token) {
      d.waitingCorridor = d.token->corridor;
      d.waitingDirection = d.token->direction;
    }
  }

  waitedLastStep_ = wait;
  if (wait) {
    if (!driftOrigin_) driftOrigin_ = self.position;
    d.mode = AgentMode::kDrift;
    d.preferredVelocity = driftVelocity(world, self.position);
  } else if (clearingTarget) {
    // Out of its goal's corridor for a claim it is in the way of; it comes back by a claim.
    driftOrigin_.reset();
    d.waypoint = *clearingTarget;
    d.preferredVelocity = towards(world, self.position, d.waypoint, false);
    d.mode = AgentMode::kOrca;
  } else {
    driftOrigin_.reset();
    if (!goalAtMouthKnown_) noteGoalAtMouth(world);
    const std::optional<Vec2> yieldTo =
        behaviour_.yieldAtGoal ? yieldTarget(world, self.position) : std::nullopt;
    if (yieldTo) d.waypoint = *yieldTo;
    d.preferredVelocity =
        towards(world, self.position, d.waypoint, waypoints_.onFinalLeg() && !yieldTo);
    if (!yieldTo && !parked && behaviour_.yieldAtGoal) {
      if (const AgentState* ahead = aheadAtSharedWaypoint(world, self.position)) {
        const Vec2 away = self.position - ahead->position;
        const double apart = away.norm();
        d.preferredVelocity =
            apart > 0.0 ? Vec2(away * (0.5 * world.params.maxSpeed / apart)) : Vec2::Zero();
      }
    }
    d.mode = parked ? AgentMode::kParked : AgentMode::kOrca;
  }
  d.velocity =
      computeOrcaVelocity(MovingDisc{self.position, self.velocity}, d.preferredVelocity,
                          neighbours_, world.obstacles, world.grid, world.params, scratch_, walls_);
  return d;
}

}  // namespace corca
