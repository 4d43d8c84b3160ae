// GetWaypoint (paper, Algorithm 3): popping waypoints and repairing lost sight.
#include "common/policy/waypoint_follower.h"

#include <gtest/gtest.h>

#include "common/planning/line_of_sight.h"
#include "tests/unit/test_grids.h"

namespace corca {
namespace {

// A wall with a one-cell opening at (3, 2).
Grid wallWithOpening() {
  return test::gridFromRows({
      "...@...",
      "...@...",
      ".......",
      "...@...",
      "...@...",
  });
}

TEST(WaypointFollower, PopsAWaypointOnceReached) {
  const Grid grid = wallWithOpening();
  const StaticWorld world(grid, Params{});
  WaypointFollower follower({grid.centre({0, 2}), grid.centre({3, 2}), grid.centre({6, 2})});
  follower.update(world, grid.centre({0, 2}), true);
  EXPECT_TRUE(follower.current().isApprox(grid.centre({3, 2})));
  follower.update(world, grid.centre({3, 2}), true);
  EXPECT_TRUE(follower.current().isApprox(grid.centre({6, 2})));
  EXPECT_TRUE(follower.onFinalLeg());
}

// Held up in front of an opening and pushed along the wall without leaving its cell, an agent
// can lose sight of the opening it was heading for; it must notice without changing cell.
TEST(WaypointFollower, HeldUpAgentNoticesLostSightWithinOneCell) {
  const Grid grid = wallWithOpening();
  const StaticWorld world(grid, Params{});
  const Vec2 opening = grid.centre({3, 2});
  WaypointFollower follower({grid.centre({0, 2}), opening, grid.centre({6, 2})});
  for (int step = 0; step < 30; ++step) follower.update(world, Vec2(2.5, 2.5), true);
  ASSERT_TRUE(follower.current().isApprox(opening));
  EXPECT_EQ(follower.repairs(), 0u);
  // Still in cell (2, 2), now beside the opening's lower corner.
  follower.update(world, Vec2(2.72, 2.1), true);
  EXPECT_EQ(follower.repairs(), 1u);
  EXPECT_FALSE(follower.current().isApprox(opening));
}

// An agent passing through a cell is left to the cell test: a nudge off its leg right after it
// entered the cell does not re-route it.
TEST(WaypointFollower, MovingAgentIsRecheckedOnlyOnEnteringACell) {
  const Grid grid = wallWithOpening();
  const StaticWorld world(grid, Params{});
  const Vec2 opening = grid.centre({3, 2});
  WaypointFollower follower({grid.centre({0, 2}), opening, grid.centre({6, 2})});
  follower.update(world, Vec2(2.5, 2.5), true);
  follower.update(world, Vec2(2.72, 2.1), true);
  EXPECT_EQ(follower.repairs(), 0u);
}

// Moving straight along a clear leg keeps it clear: no test, no repair, whatever the distance.
TEST(WaypointFollower, MovingAlongAClearLegKeepsIt) {
  const Grid grid = wallWithOpening();
  const StaticWorld world(grid, Params{});
  WaypointFollower follower({grid.centre({0, 2}), grid.centre({6, 2})});
  for (double x = 0.5; x < 6.0; x += 0.1) follower.update(world, Vec2(x, 2.5), true);
  EXPECT_EQ(follower.repairs(), 0u);
}

// Pushed through the opening by the agent behind it, an agent that never came within tolerance
// of the opening's centre goes on to the next waypoint instead of turning back for that point.
TEST(WaypointFollower, AgentPushedPastAWaypointGoesOn) {
  const Grid grid = wallWithOpening();
  const StaticWorld world(grid, Params{});
  const Vec2 opening = grid.centre({3, 2});
  WaypointFollower before({grid.centre({0, 2}), opening, grid.centre({6, 2})});
  before.update(world, Vec2(2.8, 2.5), true);  // as far short of the opening
  EXPECT_TRUE(before.current().isApprox(opening));

  WaypointFollower past({grid.centre({0, 2}), opening, grid.centre({6, 2})});
  past.update(world, Vec2(4.2, 2.5), true);
  EXPECT_TRUE(past.current().isApprox(grid.centre({6, 2})));
  EXPECT_EQ(past.repairs(), 0u);
}

// Lost sight of a waypoint straight down its column, an agent pushed to the side of its cell is
// repaired from where it stands: the new waypoint lies ahead of it, in sight, not back at its
// cell's centre (where, in a run, a parked agent stood in its way).
TEST(WaypointFollower, RepairIsPulledFromTheAgentsPosition) {
  const Grid grid = test::gridFromRows({
      ".....",
      ".....",
      ".....",
      ".@...",
      ".....",
      ".....",
  });
  const StaticWorld world(grid, Params{});
  const Vec2 at(2.02, 0.5);
  const Vec2 far = grid.centre({2, 5});
  ASSERT_FALSE(lineOfSight(grid, at, far, world.params.radius));
  WaypointFollower follower({grid.centre({2, 0}), far});
  follower.update(world, at, true);
  ASSERT_EQ(follower.repairs(), 1u);
  EXPECT_GT(follower.current().y(), grid.centre({2, 0}).y() + 0.5);
  EXPECT_TRUE(lineOfSight(grid, at, follower.current(), world.params.velocityRadius()));
  EXPECT_TRUE(lineOfSight(grid, follower.current(), far, world.params.velocityRadius()));
}

}  // namespace
}  // namespace corca
