#include "common/policy/agent_yield.h"

#include "common/policy/agent_geometry.h"

namespace corca {
namespace {

using agent_geometry::bodyWidth;
using agent_geometry::roomAlong;
using agent_geometry::sideOfLine;

// A neighbour's waypoint within half a cell of the goal is the goal's cell (waypoints are cell
// centres): the square of that half, in cell sizes.
constexpr double kHalfCellSq = 0.25;
// Pressed against the agent: within a body's width and this much, m. ORCA keeps agents that push
// against each other a few centimetres apart, never exactly touching.
constexpr double kPressedGap = 0.05;
// A neighbour held up in front of this agent counts from a little further (m beyond a body's
// width) and when slower than a tenth of the top speed (the square of that share): ORCA keeps an
// agent that heads straight at a parked one creeping towards it, never quite pressed.
constexpr double kHeldUpGap = 0.3;
constexpr double kHeldUpSpeedShareSq = 0.01;
// Near its goal for a goal taker: within two bodies' widths of it (the square of that count), so
// a neighbour standing on the goal is close enough to be in the agent's way.
constexpr double kGoalTakerBodiesSq = 4.0;
// Pressed against a neighbour on the way to the same waypoint: within a body's width and this
// much, m, a little looser than kPressedGap as both press towards one point.
constexpr double kSharedWaypointGap = 0.1;
// Two waypoints are the same point: both are the same cell's centre, equal up to rounding.
constexpr double kSameWaypointSq = 1e-12;
// Backing away from the neighbour that passes first goes at half the top speed: it only has to
// clear that one's way, not leave its own.
constexpr double kBackAwaySpeedShare = 0.5;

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
  const Vec2 to = from + bodyWidth(world.params) * dir;
  if (world.corridors.corridorAt(world.grid.cellAt(to)) < 0 && roomAlong(world, from, dir))
    return to;
  return std::nullopt;
}

// The yield's rules over one step's view.
class Yield {
 public:
  Yield(const Neighbourhood& around, const std::optional<Vec2>& intoMouth)
      : around_(around), world_(around.world), intoMouth_(intoMouth) {}

  std::optional<Vec2> target() const;
  // The neighbour nearer to this agent's waypoint that it must give way to there, if any.
  const AgentState* aheadAtSharedWaypoint() const;

 private:
  Vec2 yieldPoint(const AgentState& s) const;
  std::optional<Vec2> offTheirLine(const AgentState& s) const;
  std::optional<Vec2> clearOfGoalTaker() const;
  std::optional<Vec2> aheadOfEntrant() const;

  const Neighbourhood& around_;
  const StaticWorld& world_;
  const std::optional<Vec2>& intoMouth_;
};

// Algorithm 3, lines 9-11: an agent sitting on its goal while it blocks a neighbour heads for the
// neighbour's position, which breaks the standoff of zero preferred velocity. Blocking is the
// paper's case (the goal is the neighbour's current waypoint) or, more generally, a neighbour
// pressed against this agent whose straight way to its waypoint runs through it: a parked agent
// otherwise pins an agent in a pocket where ORCA's best velocity is zero.
std::optional<Vec2> Yield::target() const {
  if (!around_.onFinalLeg) return std::nullopt;
  const Vec2& position = around_.position;
  const Vec2& goal = around_.goal;
  // At a corridor's mouth the way in goes through the goal: pushed a little off it, the agent
  // still stands in the way, and heading back onto it presses it against the agent coming
  // through, the two held there pressed together. Once pushed into the corridor, the way out of
  // everyone's way is back onto its goal, unless someone comes in through that mouth.
  const double offGoalSq = absSq(goal - position);
  if (offGoalSq >= world_.params.goalTolerance * world_.params.goalTolerance) {
    if (const auto clear = clearOfGoalTaker()) return clear;
    const double cellSq = world_.grid.cellSize() * world_.grid.cellSize();
    if (!intoMouth_) return std::nullopt;
    if (world_.corridors.corridorAt(world_.grid.cellAt(position)) >= 0) return aheadOfEntrant();
    if (offGoalSq >= cellSq) return std::nullopt;
  }
  const double sameCellSq = kHalfCellSq * world_.grid.cellSize() * world_.grid.cellSize();
  const double body = bodyWidth(world_.params);
  const double pressedSq = (body + kPressedGap) * (body + kPressedGap);
  const double heldUpSq = (body + kHeldUpGap) * (body + kHeldUpGap);
  const double heldUpSpeedSq =
      kHeldUpSpeedShareSq * world_.params.maxSpeed * world_.params.maxSpeed;
  for (const auto& [d, s] : around_.neighbours) {
    if (s->mode == AgentMode::kParked) continue;
    // A neighbour waiting for the corridor at whose mouth the goal lies has that mouth, the goal,
    // as its waypoint, but is not coming yet: yielding to it would walk the agent off its goal
    // towards the waiting crowd, into the way of the one granted the corridor.
    if (s->mode != AgentMode::kDrift && absSq(s->waypoint - goal) < sameCellSq)
      return yieldPoint(*s);
    const bool close = d < pressedSq || (d < heldUpSq && absSq(s->velocity) < heldUpSpeedSq);
    if (close && s->preferredVelocity.dot(position - s->position) > 0.0 &&
        distSqPointSegment(s->position, s->waypoint, goal) < body * body) {
      return yieldPoint(*s);
    }
  }
  return std::nullopt;
}

// Near its goal with a neighbour on its way elsewhere standing on it, and in that neighbour's way
// out: the agent steps off the neighbour's line, as a parked one would, and comes back once it
// has gone. Heading for its goal instead, it can press the neighbour into a corner next to the
// goal (one pushed there while it waited for another corridor), where neither can move again.
std::optional<Vec2> Yield::clearOfGoalTaker() const {
  const Vec2& position = around_.position;
  const Vec2& goal = around_.goal;
  const double body = bodyWidth(world_.params);
  if (absSq(goal - position) >= kGoalTakerBodiesSq * body * body) return std::nullopt;
  for (const auto& [d, s] : around_.neighbours) {
    if (s->mode != AgentMode::kOrca || absSq(s->position - goal) >= body * body) continue;
    if (s->preferredVelocity.dot(position - s->position) > 0.0 &&
        distSqPointSegment(s->position, s->waypoint, position) < body * body) {
      return offTheirLine(*s);
    }
  }
  return std::nullopt;
}

// Pressed against a neighbour on its way to the same waypoint and farther from it: the agent
// backs away from that one and lets it pass first. Waypoints are cell centres, so agents whose
// legs meet at one pinch between obstacles share it exactly, and ORCA's reciprocal avoidance
// then holds each off it for good. Holding still is not enough: the nearer one may have to come
// closer still to see its next waypoint, and the one giving way would stand in its way.
const AgentState* Yield::aheadAtSharedWaypoint() const {
  const Vec2& target = around_.waypoint;
  const double body = bodyWidth(world_.params);
  const double reach = body + kSharedWaypointGap;
  const double mine = absSq(target - around_.position);
  for (const auto& [d, s] : around_.neighbours) {
    if (d >= reach * reach) break;  // nearest first
    if (s->mode != AgentMode::kOrca || absSq(s->waypoint - target) > kSameWaypointSq) continue;
    const double theirs = absSq(target - s->position);
    if (theirs < mine || (theirs == mine && s->id < around_.id)) return s;
  }
  return nullptr;
}

// Pushed back into the corridor it passed last, on its way to a goal at that corridor's mouth,
// with an agent on the move coming in through that mouth: it goes out the way it came, ahead of
// that agent, and passes the corridor again by a claim (CorridorTracker's retrace). Heading back
// for its goal against the entrant, it would be pushed through the whole corridor a few
// centimetres a step, stalling both. Not in a corridor it never passed: it has no claim to come
// back by, and out at the far end it would meet the entrant's stream head-on.
std::optional<Vec2> Yield::aheadOfEntrant() const {
  const Grid& grid = world_.grid;
  const Vec2& position = around_.position;
  const std::optional<CorridorTracker::Passage>& passed = around_.lastPassed;
  if (!passed || world_.corridors.corridorAt(grid.cellAt(position)) != passed->corridor)
    return std::nullopt;
  const Vec2 towardsExit = grid.centre(passed->exitSide) - position;
  for (const auto& [d, s] : around_.neighbours) {
    if (s->mode == AgentMode::kParked || s->mode == AgentMode::kDrift) continue;
    const Vec2 toThem = s->position - position;
    if (toThem.dot(towardsExit) > 0.0 && s->preferredVelocity.dot(toThem) < 0.0)
      return grid.centre(passed->entrySide);
  }
  return std::nullopt;
}

// Where to yield to: the neighbour's position, as the paper has it, unless that would take the
// agent into a corridor without a token, in the way of a direction that may be granted: when the
// neighbour stands in one, or the agent's goal is at a corridor's mouth, where changing places
// with the neighbours heading in takes it into the corridor, to be pushed through the opening
// and back. It steps aside off the neighbour's line instead, where there is room outside every
// corridor.
Vec2 Yield::yieldPoint(const AgentState& s) const {
  const Grid& grid = world_.grid;
  const CorridorMap& corridors = world_.corridors;
  if (absSq(s.preferredVelocity) <= 0.0) return s.position;
  if (corridors.corridorAt(grid.cellAt(s.position)) < 0 && !intoMouth_) return s.position;
  if (intoMouth_) {
    // Whoever comes through the mouth passes the goal's cell along the corridor's axis, however
    // it approaches: off that axis, along the wall around the mouth, on the side away from the
    // neighbour. Stepping off the neighbour's own line instead, an agent met by one coming in at
    // an angle would step across its way and be pushed into the corridor ahead of it.
    const Vec2& goal = around_.goal;
    Vec2 across(-intoMouth_->y(), intoMouth_->x());
    if (across.dot(s.position - goal) > 0.0) across = -across;
    for (const Vec2& dir : {across, Vec2(-across)})
      if (const auto to = bodyAside(world_, goal, dir)) return *to;
  }
  return offTheirLine(s).value_or(s.position);
}

// A body's width off the neighbour's line, with room on the way and outside every corridor.
// Room is judged where the agent stands, then from its cell's centre: pressed off its goal
// towards the wall beside a mouth, it has no room where it stands, and heading for the
// neighbour's position instead would walk it into the corridor.
std::optional<Vec2> Yield::offTheirLine(const AgentState& s) const {
  const Grid& grid = world_.grid;
  const Vec2& position = around_.position;
  const Vec2 side = sideOfLine(s, position);
  const Vec2 centre = grid.centre(grid.cellAt(position));
  for (const Vec2& from : {position, centre})
    for (const Vec2& dir : {side, Vec2(-side)})
      if (const auto to = bodyAside(world_, from, dir)) return to;
  return std::nullopt;
}

}  // namespace

GoalMouth findGoalMouth(const StaticWorld& world, const Vec2& goal) {
  return GoalMouth{true, intoCorridorFromMouth(world, goal)};
}

YieldDecision yieldAtGoal(const Neighbourhood& around, const GoalMouth& mouth, bool parked) {
  const Yield yield(around, mouth.into);
  YieldDecision decision;
  decision.target = yield.target();
  if (decision.target || parked) return decision;
  if (const AgentState* ahead = yield.aheadAtSharedWaypoint()) {
    const Vec2 away = around.position - ahead->position;
    const double apart = away.norm();
    decision.velocity =
        apart > 0.0 ? Vec2(away * (kBackAwaySpeedShare * around.world.params.maxSpeed / apart))
                    : Vec2::Zero();
  }
  return decision;
}

}  // namespace corca
