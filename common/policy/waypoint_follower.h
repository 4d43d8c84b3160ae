// GetWaypoint, lines 2-8 of the paper's Algorithm 3: pop a waypoint once reached, and when the
// current waypoint drops out of sight (the agent was pushed off its path), plan a grid path to it
// and string-pull it into intermediate waypoints.
#pragma once

#include <cstddef>
#include <vector>

#include "common/world/static_world.h"

namespace corca {

class WaypointFollower {
 public:
  explicit WaypointFollower(std::vector<Vec2> waypoints);

  void update(const StaticWorld& world, const Vec2& position, bool repairLineOfSight);
  // An agent whose radius is not the run's (issue 21 item 3): sight and repaired legs are tested
  // with its own true radius and its own radius plus the margin. Unset: the parameters'.
  void setBody(double radius, double velocityRadius) {
    radius_ = radius;
    velocityRadius_ = velocityRadius;
  }

  const Vec2& current() const { return waypoints_[next_]; }
  const Vec2& goal() const { return waypoints_.back(); }
  bool onFinalLeg() const { return next_ + 1 == waypoints_.size(); }
  std::size_t repairs() const { return repairs_; }
  // The waypoints still ahead, the current one first (what a -MAPF fallback join reports).
  void remaining(std::vector<Vec2>& out) const {
    out.assign(waypoints_.begin() + static_cast<std::ptrdiff_t>(next_), waypoints_.end());
  }
  // After a fallback moved the agent to `point` on its route: aim at the end of the route leg
  // nearest to `point`, so the agent does not go back for waypoints it has passed.
  void skipTowards(const Vec2& point);
  // A restarted agent that knows only where it is: aim at the end of the route leg nearest to
  // `point`, the first leg included (skipTowards looks only ahead of the current waypoint).
  // Line-of-sight repair then finds the way if that end is out of sight.
  void resumeNear(const Vec2& point);

 private:
  void repair(const StaticWorld& world, const Vec2& position);
  // Whether the current leg may have lost sight since it was last checked at `checkedAt_`.
  bool movedOffCheckedLeg(const Vec2& position) const;

  std::vector<Vec2> waypoints_;
  std::size_t next_ = 0;
  std::size_t repairs_ = 0;
  // Sight is re-checked when the waypoint changes; when the agent changes cell, unless it is
  // still within the clearance the last check found (`checkedSlack_`) of the checked leg, which
  // keeps the new leg clear; and, once it has stayed in one cell for a while (held up), when it
  // has moved off the checked leg by that clearance: an agent pushed along a wall inside one
  // cell can lose sight of an opening without changing cell. Agents that keep moving are left
  // to the cell test: re-routing them at every lateral nudge in a crowd does more harm.
  Cell checkedCell_{-1, -1};
  int stepsInCell_ = 0;
  Vec2 checkedAt_ = Vec2::Zero();
  double checkedSlack_ = 0.0;
  double radius_ = -1.0;  // < 0: the parameters'
  double velocityRadius_ = -1.0;
  double trueRadius(const StaticWorld& world) const;
  double clearance(const StaticWorld& world) const;
  std::size_t checkedIndex_ = static_cast<std::size_t>(-1);
};

}  // namespace corca
