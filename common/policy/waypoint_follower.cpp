#include "common/policy/waypoint_follower.h"

#include <algorithm>

#include "common/planning/grid_search.h"
#include "common/planning/line_of_sight.h"
#include "common/planning/string_pull.h"

namespace corca {
namespace {

// A check also tests this much more than the radius, so that most later steps can skip it.
constexpr double kCheckSlack = 0.1;
// Steps in one cell after which an agent counts as held up.
constexpr int kHeldUpSteps = 20;
// A leg that only just clears a wall is re-checked after moves off it this small (m).
constexpr double kGrazingTolerance = 0.005;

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
  while (!onFinalLeg() && absSq(current() - position) < tolSq &&
         (!repairLineOfSight || lineOfSight(world.grid, position, waypoints_[next_ + 1],
                                            world.params.velocityRadius()))) {
    ++next_;
  }
  if (!repairLineOfSight) return;

  const Cell cell = world.grid.cellAt(position);
  if (cell != checkedCell_) {
    checkedCell_ = cell;
    stepsInCell_ = 0;
  } else if (next_ == checkedIndex_ &&
             (++stepsInCell_ < kHeldUpSteps || !movedOffCheckedLeg(position))) {
    return;
  }
  checkedAt_ = position;
  checkedIndex_ = next_;
  // The true radius decides "out of sight": testing with the margin would fire on every nudge
  // towards a wall. Repaired legs are pulled with the margin, as the plan's were.
  const double r = world.params.radius;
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
  if (!path) return;
  std::vector<Vec2> pulled = stringPull(grid, *path, world.params.velocityRadius());
  if (pulled.size() < 2) return;
  pulled.pop_back();  // that is the current waypoint, already in the list
  // Start from the current cell's centre unless the next pulled point is directly visible.
  const std::size_t first =
      pulled.size() > 1 && lineOfSight(grid, position, pulled[1], world.params.radius) ? 1 : 0;
  waypoints_.insert(waypoints_.begin() + static_cast<std::ptrdiff_t>(next_),
                    pulled.begin() + static_cast<std::ptrdiff_t>(first), pulled.end());
  checkedIndex_ = next_;
  ++repairs_;
}

}  // namespace corca
