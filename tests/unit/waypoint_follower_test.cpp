// GetWaypoint (paper, Algorithm 3): popping waypoints and repairing lost sight.
#include "common/policy/waypoint_follower.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace corca
