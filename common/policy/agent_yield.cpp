// Yielding at the goal (paper, Algorithm 3, lines 9-11): when a parked agent gives way to a
// neighbour, and where it goes, with the exceptions corridors and their mouths call for.
#include <optional>

#include "common/policy/agent.h"
#include "common/policy/agent_geometry.h"

namespace corca {
namespace {

using agent_geometry::roomAlong;
using agent_geometry::sideOfLine;

// Outside every corridor, next to one: the unit vector from the point's cell into the corridor.
std::optional<Vec2> intoCorridorFromMouth(const StaticWorld& world, const Vec2& point) {
  const Cell cell = world.grid.cellAt(point);
  if (world.corridors.corridorAt(cell) >= 0) return std::nullopt;
  for (const Cell& o : kFourNeighbourOffsets)
    if (world.corridors.corridorAt(Cell{cell.x + o.x, cell.y + o.y}) >= 0) return Vec2(o.x, o.y);
  return std::nullopt;
}

// A body's width from `from` along `dir`, with room on the way and outside every corridor.
std::optional<Vec2> bodyAside(const StaticWorld& world, const Vec2& from, const Vec2& dir) {
  const Vec2 to = from + 2.0 * world.params.velocityRadius() * dir;
  if (world.corridors.corridorAt(world.grid.cellAt(to)) < 0 && roomAlong(world, from, dir))
    return to;
  return std::nullopt;
}

}  // namespace

void Agent::noteGoalAtMouth(const StaticWorld& world) {
  intoMouth_ = intoCorridorFromMouth(world, goal_);
  goalAtMouthKnown_ = true;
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
  // (Gap, 200 agents: the two stood so, pressed together, until the run stalled). Once pushed
  // into the corridor, the way out of everyone's way is back onto its goal, unless someone comes
  // in through that mouth.
  const double offGoalSq = absSq(goal_ - position);
  if (offGoalSq >= world.params.goalTolerance * world.params.goalTolerance) {
    if (const auto clear = clearOfGoalTaker(world, position)) return clear;
    const double cellSq = world.grid.cellSize() * world.grid.cellSize();
    if (!intoMouth_) return std::nullopt;
    if (world.corridors.corridorAt(world.grid.cellAt(position)) >= 0)
      return aheadOfEntrant(world, position);
    if (offGoalSq >= cellSq) return std::nullopt;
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
    // A neighbour waiting for the corridor at whose mouth the goal lies has that mouth, the goal,
    // as its waypoint, but is not coming yet: yielding to it walked the agent off its goal towards
    // the waiting crowd, and the one granted the corridor then found it in its way.
    if (s->mode != AgentMode::kDrift && absSq(s->waypoint - goal_) < sameCellSq)
      return yieldPoint(world, position, *s);
    const bool close = d < pressedSq || (d < heldUpSq && absSq(s->velocity) < heldUpSpeedSq);
    if (close && s->preferredVelocity.dot(position - s->position) > 0.0 &&
        distSqPointSegment(s->position, s->waypoint, goal_) < body * body) {
      return yieldPoint(world, position, *s);
    }
  }
  return std::nullopt;
}

// Near its goal with a neighbour on its way elsewhere standing on it, and in that neighbour's way
// out: the agent steps off the neighbour's line, as a parked one would, and comes back once it
// has gone. Heading for its goal, it pressed the neighbour into the corner of the room the goal
// lay in, and neither ever moved again (room, 50 agents, instance 17: the neighbour had been
// pushed through a door while waiting for another).
std::optional<Vec2> Agent::clearOfGoalTaker(const StaticWorld& world, const Vec2& position) const {
  const double body = 2.0 * world.params.velocityRadius();
  if (absSq(goal_ - position) >= 4.0 * body * body) return std::nullopt;
  for (const auto& [d, s] : ranked_) {
    if (s->mode != AgentMode::kOrca || absSq(s->position - goal_) >= body * body) continue;
    if (s->preferredVelocity.dot(position - s->position) > 0.0 &&
        distSqPointSegment(s->position, s->waypoint, position) < body * body) {
      return offTheirLine(world, position, *s);
    }
  }
  return std::nullopt;
}

// Pressed against a neighbour on its way to the same waypoint and farther from it: the agent
// backs away from that one and lets it pass first. Waypoints are cell centres, so agents whose
// legs meet at one pinch between obstacles share it exactly; each then held the other off it by
// ORCA's reciprocal avoidance, for good (random, 100 agents, instances 7 and 12). Holding still
// was not enough where the nearer one had to come closer still to see its next waypoint: the
// one giving way stood in its way (instance 10).
const AgentState* Agent::aheadAtSharedWaypoint(const StaticWorld& world,
                                               const Vec2& position) const {
  const Vec2 target = waypoints_.current();
  const double body = 2.0 * world.params.velocityRadius();
  const double reach = body + 0.1;
  const double mine = absSq(target - position);
  for (const auto& [d, s] : ranked_) {
    if (d >= reach * reach) break;  // nearest first
    if (s->mode != AgentMode::kOrca || absSq(s->waypoint - target) > 1e-12) continue;
    const double theirs = absSq(target - s->position);
    if (theirs < mine || (theirs == mine && s->id < id_)) return s;
  }
  return nullptr;
}

// Pushed back into the corridor it passed last, on its way to a goal at that corridor's mouth,
// with an agent on the move coming in through that mouth: it goes out the way it came, ahead of
// that agent, and passes the corridor again by a claim (CorridorTracker's retrace). Heading back
// for its goal against the entrant, it was pushed through the whole corridor a few centimetres a
// step, which stalled both (Gap, 200 agents, instance 20). Not in a corridor it never passed: it
// has no claim to come back by, and left at the far end it met the entrant's stream head-on
// (warehouse, 100 agents, instance 7).
std::optional<Vec2> Agent::aheadOfEntrant(const StaticWorld& world, const Vec2& position) const {
  const Grid& grid = world.grid;
  const std::optional<CorridorTracker::Passage> passed = corridors_.lastPassed();
  if (!passed || world.corridors.corridorAt(grid.cellAt(position)) != passed->corridor)
    return std::nullopt;
  const Vec2 towardsExit = grid.centre(passed->exitSide) - position;
  for (const auto& [d, s] : ranked_) {
    if (s->mode == AgentMode::kParked || s->mode == AgentMode::kDrift) continue;
    const Vec2 toThem = s->position - position;
    if (toThem.dot(towardsExit) > 0.0 && s->preferredVelocity.dot(toThem) < 0.0)
      return grid.centre(passed->entrySide);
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
  if (corridors.corridorAt(grid.cellAt(s.position)) < 0 && !intoMouth_) return s.position;
  if (intoMouth_) {
    // Whoever comes through the mouth passes the goal's cell along the corridor's axis, however
    // it approaches: off that axis, along the wall around the mouth, on the side away from the
    // neighbour. Off the neighbour's own line instead, an agent met by one coming in at an angle
    // stepped across its way and was pushed into the corridor ahead of it (Gap, 200 agents).
    Vec2 across(-intoMouth_->y(), intoMouth_->x());
    if (across.dot(s.position - goal_) > 0.0) across = -across;
    for (const Vec2& dir : {across, Vec2(-across)})
      if (const auto to = bodyAside(world, goal_, dir)) return *to;
  }
  return offTheirLine(world, position, s).value_or(s.position);
}

// A body's width off the neighbour's line, with room on the way and outside every corridor.
// Room is judged where the agent stands, then from its cell's centre: pressed off its goal
// towards the wall beside a mouth, it has no room where it stands, and heading for the
// neighbour's position instead walked it into the corridor (Gap, 200 agents, instance 20).
std::optional<Vec2> Agent::offTheirLine(const StaticWorld& world, const Vec2& position,
                                        const AgentState& s) const {
  const Grid& grid = world.grid;
  const Vec2 side = sideOfLine(s, position);
  const Vec2 centre = grid.centre(grid.cellAt(position));
  for (const Vec2& from : {position, centre})
    for (const Vec2& dir : {side, Vec2(-side)})
      if (const auto to = bodyAside(world, from, dir)) return to;
  return std::nullopt;
}

}  // namespace corca
