#include "common/policy/waypoint_follower.h"

#include <algorithm>

#include "common/planning/grid_search.h"
#include "common/planning/line_of_sight.h"
#include "common/planning/string_pull.h"

namespace corca {
namespace {

// A check also tests this much more than the radius, so that most later steps can skip it.
constexpr double kCheckSlack = 0.1;
// Steps in one cell after which an agent counts as held up: twice what crossing a cell takes at
// full speed, so an agent merely passing through is never taken for one.
constexpr int kHeldUpSteps = 20;
// A leg that only just clears a wall is re-checked after moves off it this small (m).
constexpr double kGrazingTolerance = 0.005;
// Two points are the same: both are the same cell's centre, equal up to rounding.
constexpr double kSamePointSq = 1e-12;

}  // namespace

WaypointFollower::WaypointFollower(std::vector<Vec2> waypoints) : waypoints_(std::move(waypoints)) {
  // The first waypoint is the start itself; aim at the one after it.
  next_ = waypoints_.size() > 1 ? 1 : 0;
}

void WaypointFollower::update(const StaticWorld& world, const Vec2& position,
                              bool repairLineOfSight) {
  const double tolSq = world.params.waypointTolerance * world.params.waypointTolerance;
  // With repair on, a waypoint is only passed once the next one is in sight: an agent popping
  // a waypoint off-line at a narrow opening would otherwise lose sight and loop back for ever.
  // With repair on, an agent that was pushed past its waypoint (it is within a cell of it, on
  // the side the next leg leads to) goes on as well: heading back for the exact point can trap
  // it for good against the corners of the gap it just came through. Being on the next leg's
  // side is enough; requiring it to be beyond the waypoint along the leg it came by too would
  // save sight tests but leave more agents trapped in rooms (docs/benchmarks.md, "Why the
  // policy's rules are as they are").
  const double passedSq = world.grid.cellSize() * world.grid.cellSize();
  while (!onFinalLeg()) {
    const Vec2& next = waypoints_[next_ + 1];
    const Vec2 beyond = position - current();
    const double distSq = absSq(beyond);
    const bool reached = distSq < tolSq;
    const bool pushedPast =
        repairLineOfSight && distSq < passedSq && beyond.dot(next - current()) > 0.0;
    if (!reached && !pushedPast) break;
    if (repairLineOfSight && !lineOfSight(world.grid, position, next, clearance(world))) break;
    ++next_;
  }
  if (!repairLineOfSight) return;

  const Cell cell = world.grid.cellAt(position);
  if (cell != checkedCell_) {
    checkedCell_ = cell;
    stepsInCell_ = 0;
    // Still within the clearance of the last test: the leg from here lies inside the capsule
    // that test found clear, so sight needs no new test (most cell changes of a moving agent).
    if (next_ == checkedIndex_ && !movedOffCheckedLeg(position)) return;
  } else if (next_ == checkedIndex_ &&
             (++stepsInCell_ < kHeldUpSteps || !movedOffCheckedLeg(position))) {
    return;
  }
  checkedAt_ = position;
  checkedIndex_ = next_;
  // The true radius decides "out of sight": testing with the margin would fire on every nudge
  // towards a wall. Repaired legs are pulled with the margin, as the plan's were.
  const double r = trueRadius(world);
  if (lineOfSight(world.grid, position, current(), r + kCheckSlack)) {
    checkedSlack_ = kCheckSlack;
  } else if (lineOfSight(world.grid, position, current(), r)) {
    checkedSlack_ = 0.0;  // grazing a wall: any move off the leg may break it
  } else {
    repair(world, position);
    checkedSlack_ = 0.0;
  }
}

bool WaypointFollower::movedOffCheckedLeg(const Vec2& position) const {
  // Every point of the leg from `position` lies within `offset` of the checked leg: the lateral
  // distance while the agent has moved forward along it, the whole move otherwise.
  const Vec2 moved = position - checkedAt_;
  const Vec2 leg = current() - checkedAt_;
  const double legSq = absSq(leg);
  const double along = moved.dot(leg);
  double offsetSq = absSq(moved);
  if (legSq > 0.0 && along >= 0.0 && along <= legSq) offsetSq -= along * along / legSq;
  const double slack = std::max(checkedSlack_, kGrazingTolerance);
  return offsetSq >= slack * slack;
}

void WaypointFollower::resumeNear(const Vec2& point) {
  // From the first waypoint on, skipTowards considers every leg.
  next_ = 0;
  skipTowards(point);
  checkedCell_ = Cell{-1, -1};
  checkedIndex_ = static_cast<std::size_t>(-1);
}

void WaypointFollower::skipTowards(const Vec2& point) {
  std::size_t best = next_;
  double bestSq = absSq(waypoints_[next_] - point);
  for (std::size_t j = next_ + 1; j < waypoints_.size(); ++j) {
    const double d = distSqPointSegment(waypoints_[j - 1], waypoints_[j], point);
    if (d < bestSq) {
      bestSq = d;
      best = j;
    }
  }
  next_ = best;
}

void WaypointFollower::repair(const StaticWorld& world, const Vec2& position) {
  const Grid& grid = world.grid;
  const Cell from = grid.cellAt(position);
  const Cell to = grid.cellAt(current());
  if (grid.blocked(from) || from == to) return;
  const auto path = shortestPath4(grid, from, to);
  if (!path || path->size() < 2) return;
  // The repaired path is pulled from where the agent stands, as the paper says, not from its
  // cell's centre: an agent pushed aside by a parked one that stands near that centre would be
  // sent straight back behind it, again and again. The leg from the position is kept clear with
  // the margin where it can be, with the true radius only when the agent is already that close
  // to a wall.
  const auto lastVisible = [&](double radius) {
    std::size_t k = 0;
    while (k + 1 < path->size() && lineOfSight(grid, position, grid.centre((*path)[k + 1]), radius))
      ++k;
    return k;
  };
  std::size_t first = lastVisible(clearance(world));
  if (first == 0) first = lastVisible(trueRadius(world));
  const std::vector<Cell> rest(path->begin() + static_cast<std::ptrdiff_t>(first), path->end());
  std::vector<Vec2> pulled = stringPull(grid, rest, clearance(world));
  // The last pulled point is the current waypoint's cell; the waypoint itself is already listed.
  if (pulled.size() > 1 || absSq(pulled.back() - current()) < kSamePointSq) pulled.pop_back();
  if (pulled.empty()) return;
  waypoints_.insert(waypoints_.begin() + static_cast<std::ptrdiff_t>(next_), pulled.begin(),
                    pulled.end());
  checkedIndex_ = next_;
  ++repairs_;
}

double WaypointFollower::trueRadius(const StaticWorld& world) const {
  return radius_ < 0.0 ? world.params.radius : radius_;
}

double WaypointFollower::clearance(const StaticWorld& world) const {
  return velocityRadius_ < 0.0 ? world.params.velocityRadius() : velocityRadius_;
}

}  // namespace corca
