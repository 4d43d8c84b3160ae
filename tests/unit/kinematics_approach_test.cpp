// Continuous-time contact geometry (issue 21, item 4): contacts between integration steps that
// the steps' ends miss.
#include <gtest/gtest.h>

#include "common/kinematics/closest_approach.h"
#include "tests/unit/test_grids.h"

namespace corca {
namespace {

TEST(KinematicsApproach, DiscsCrossingBetweenStepsAreClosestInTheMiddle) {
  // Two centres swapping places along x within one 10 ms step: 1 m apart at both ends.
  const Approach a = closestApproach(Vec2(0, 0), Vec2(1, 0), Vec2(1, 0.1), Vec2(0, 0.1), 0.01);
  EXPECT_NEAR(a.distance, 0.1, 1e-12);
  EXPECT_NEAR(a.time, 0.005, 1e-12);
  // At the true radius (reach 0.6) they touch from the moment they are 0.6 apart: |dx| =
  // sqrt(0.36 - 0.01), dx = 1 - 2 s.
  const auto first = firstCloserThan(Vec2(0, 0), Vec2(1, 0), Vec2(1, 0.1), Vec2(0, 0.1), 0.01, 0.6);
  ASSERT_TRUE(first.has_value());
  EXPECT_NEAR(*first, 0.01 * 0.5 * (1.0 - std::sqrt(0.35)), 1e-12);
}

TEST(KinematicsApproach, ParallelMovesStayAtTheirDistanceFromTheStart) {
  const Approach a = closestApproach(Vec2(0, 0), Vec2(1, 0), Vec2(0, 2), Vec2(1, 2), 0.1);
  EXPECT_DOUBLE_EQ(a.distance, 2.0);
  EXPECT_DOUBLE_EQ(a.time, 0.0);
  // Moving apart: closest at the start, no contact at a reach below the start distance.
  const Approach apart = closestApproach(Vec2(0, 0), Vec2(-1, 0), Vec2(1, 0), Vec2(2, 0), 0.1);
  EXPECT_DOUBLE_EQ(apart.distance, 1.0);
  EXPECT_DOUBLE_EQ(apart.time, 0.0);
  EXPECT_FALSE(firstCloserThan(Vec2(0, 0), Vec2(-1, 0), Vec2(1, 0), Vec2(2, 0), 0.1, 0.9));
}

TEST(KinematicsApproach, ContactStartsAtZeroInsideAndNeverWhenOnlyTouching) {
  EXPECT_EQ(firstCloserThan(Vec2(0, 0), Vec2(0, 0), Vec2(0.5, 0), Vec2(3, 0), 0.1, 0.6), 0.0);
  // Grazing at exactly the reach (closest distance 0.5) is no contact.
  EXPECT_FALSE(firstCloserThan(Vec2(-1, 0), Vec2(1, 0), Vec2(0, 0.5), Vec2(0, 0.5), 0.1, 0.5));
  // Closing in, but not within this step.
  EXPECT_FALSE(firstCloserThan(Vec2(0, 0), Vec2(0.1, 0), Vec2(1, 0), Vec2(1, 0), 0.1, 0.6));
}

TEST(KinematicsApproach, SweptDiscFindsTheCornerItCutsBetweenSteps) {
  const Grid grid = test::gridFromRows({
      "....",
      ".@..",
      "....",
  });
  // The centre runs diagonally past the corner (1, 1) of cell (1, 1), 0.25 m from it at the
  // middle of the move; both ends are more than 0.5 m from the cell.
  const Vec2 corner(1.0, 1.0);
  const Vec2 passing = corner - 0.25 * Vec2(1, 1).normalized();
  const Vec2 along = 0.5 * Vec2(1, -1).normalized();
  const Vec2 p0 = passing - along;
  const Vec2 p1 = passing + along;
  for (const Vec2& end : {p0, p1})
    EXPECT_GT(distSqPointBox(grid.cellMin({1, 1}), grid.cellMax({1, 1}), end), 0.25);
  const std::vector<Cell> cut = blockedCellsSwept(grid, p0, p1, 0.3);
  ASSERT_EQ(cut.size(), 1u);
  EXPECT_EQ(cut.front(), (Cell{1, 1}));
  // Along the top border the off-map row counts as a wall.
  const std::vector<Cell> border = blockedCellsSwept(grid, Vec2(2.5, 0.2), Vec2(3.5, 0.2), 0.3);
  ASSERT_FALSE(border.empty());
  for (const Cell& c : border) EXPECT_TRUE(c.y == -1 || c.x == 4) << toString(c);
  EXPECT_TRUE(blockedCellsSwept(grid, Vec2(2.5, 1.5), Vec2(3.5, 1.5), 0.3).empty());
}

}  // namespace
}  // namespace corca
