#include "common/policy/agent.h"

#include <algorithm>

#include "common/planning/line_of_sight.h"

namespace corca {
namespace {

// How far beyond a pusher's reach an agent on the move keeps a drifting one from drifting back, m.
constexpr double kDriftHoldMargin = 0.5;

// Outside every corridor, next to one.
bool atCorridorMouth(const StaticWorld& world, const Vec2& point) {
  const Cell cell = world.grid.cellAt(point);
  if (world.corridors.corridorAt(cell) >= 0) return false;
  for (const Cell& o : kFourNeighbourOffsets)
    if (world.corridors.corridorAt(Cell{cell.x + o.x, cell.y + o.y}) >= 0) return true;
  return false;
}

// The unit vector across a neighbour's heading (its preferred velocity, not zero) pointing to the
// side of its line that `position` is on: the way off that line.
Vec2 sideOfLine(const AgentState& s, const Vec2& position) {
  const Vec2 unit = s.preferredVelocity / s.preferredVelocity.norm();
  const Vec2 side(-unit.y(), unit.x());
  return side.dot(position - s.position) < 0.0 ? Vec2(-side) : side;
}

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

// Room for a body's width from `from` along `dir` (a unit vector), by the true radius.
bool roomAlong(const StaticWorld& world, const Vec2& from, const Vec2& dir) {
  const double body = 2.0 * world.params.velocityRadius();
  return lineOfSight(world.grid, from, from + body * dir, world.params.radius);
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

// Algorithm 3, lines 9-11: an agent sitting on its goal while it blocks a neighbour heads for the
// neighbour's position, which breaks the standoff of zero preferred velocity. Blocking is the
// paper's case (the goal is the neighbour's current waypoint) or, more generally, a neighbour
// pressed against this agent whose straight way to its waypoint runs through it: a parked agent
// otherwise pins an agent in a pocket where ORCA's best velocity is zero.
std::optional<Vec2> Agent::yieldTarget(const StaticWorld& world, const Vec2& position) const {
  if (!waypoints_.onFinalLeg()) return std::nullopt;
  // At a corridor's mouth the way in goes through the goal: pushed a little off it, the agent
  // still stands in the way, and heading back onto it presses it against the agent coming through
  // (Gap, 200 agents: the two stood so, pressed together, until the run stalled). Not once pushed
  // into the corridor: there the way out of everyone's way is back onto its goal.
  const double offGoalSq = absSq(goal_ - position);
  if (offGoalSq >= world.params.goalTolerance * world.params.goalTolerance) {
    const double cellSq = world.grid.cellSize() * world.grid.cellSize();
    if (offGoalSq >= cellSq || !goalAtMouth_ ||
        world.corridors.corridorAt(world.grid.cellAt(position)) >= 0)
      return std::nullopt;
  }
  const double sameCellSq = 0.25 * world.grid.cellSize() * world.grid.cellSize();
  const double body = 2.0 * world.params.velocityRadius();
  const double pressedSq = (body + 0.05) * (body + 0.05);
  // A neighbour held up in front of this agent counts from a little further: ORCA keeps an agent
  // that heads straight at a parked one creeping towards it, never quite pressed.
  const double heldUpSq = (body + 0.3) * (body + 0.3);
  const double heldUpSpeedSq = 0.01 * world.params.maxSpeed * world.params.maxSpeed;
  for (const auto& [d, s] : ranked_) {
    if (s->mode == AgentMode::kParked) continue;
    if (absSq(s->waypoint - goal_) < sameCellSq) return yieldPoint(world, position, *s);
    const bool close = d < pressedSq || (d < heldUpSq && absSq(s->velocity) < heldUpSpeedSq);
    if (close && s->preferredVelocity.dot(position - s->position) > 0.0 &&
        distSqPointSegment(s->position, s->waypoint, goal_) < body * body) {
      return yieldPoint(world, position, *s);
    }
  }
  return std::nullopt;
}

// Where to yield to: the neighbour's position, as the paper has it, unless that would take the
// agent into a corridor without a token, in the way of a direction that may be granted: when the
// neighbour stands in one, or the agent's goal is at a corridor's mouth, where yielding by
// changing places with the neighbours heading in was how it ended up in the corridor (Gap, 200
// agents: pushed through the opening and back for thousands of steps). It steps aside off the
// neighbour's line instead, where there is room outside every corridor.
Vec2 Agent::yieldPoint(const StaticWorld& world, const Vec2& position, const AgentState& s) const {
  const Grid& grid = world.grid;
  const CorridorMap& corridors = world.corridors;
  if (absSq(s.preferredVelocity) <= 0.0) return s.position;
  if (corridors.corridorAt(grid.cellAt(s.position)) < 0 && !goalAtMouth_) return s.position;
  const Vec2 side = sideOfLine(s, position);
  const double body = 2.0 * world.params.velocityRadius();
  for (const Vec2& dir : {side, Vec2(-side)}) {
    const Vec2 to = position + body * dir;
    if (corridors.corridorAt(grid.cellAt(to)) < 0 && roomAlong(world, position, dir)) return to;
  }
  return s.position;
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
  // With every corridor of its plan behind it, and its goal in none, the tracker has nothing
  // left to say.
  if (behaviour_.dependencies && corridors_.hasWork()) {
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
    if (!goalAtMouthKnown_) {
      goalAtMouth_ = atCorridorMouth(world, goal_);
      goalAtMouthKnown_ = true;
    }
    const std::optional<Vec2> yieldTo =
        behaviour_.yieldAtGoal ? yieldTarget(world, self.position) : std::nullopt;
    if (yieldTo) d.waypoint = *yieldTo;
    d.preferredVelocity =
        towards(world, self.position, d.waypoint, waypoints_.onFinalLeg() && !yieldTo);
    d.mode = parked ? AgentMode::kParked : AgentMode::kOrca;
  }
  d.velocity =
      computeOrcaVelocity(MovingDisc{self.position, self.velocity}, d.preferredVelocity,
                          neighbours_, world.obstacles, world.grid, world.params, scratch_, walls_);
  return d;
}

}  // namespace corca
