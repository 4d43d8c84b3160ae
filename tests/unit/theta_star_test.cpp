#include "common/planning/theta_star.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "common/planning/line_of_sight.h"
#include "tests/unit/test_grids.h"

namespace corca {
namespace {

using test::gridFromRows;
using test::randomGrid;

double pathLength(const std::vector<Vec2>& path) {
  double length = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) length += (path[i] - path[i - 1]).norm();
  return length;
}

// Shortest 8-connected, no-corner-cutting path length by plain Bellman-Ford relaxation: slow but
// obviously right, which is what a reference should be.
double eightConnectedLength(const Grid& grid, Cell start, Cell goal) {
  std::vector<double> dist(grid.cellCount(), std::numeric_limits<double>::infinity());
  dist[grid.index(start)] = 0.0;
  for (bool changed = true; changed;) {
    changed = false;
    for (int i = 0; i < grid.cellCount(); ++i) {
      const Cell c = grid.cellOf(i);
      if (grid.blocked(c) || std::isinf(dist[i])) continue;
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const Cell n{c.x + dx, c.y + dy};
          if ((dx == 0 && dy == 0) || grid.blocked(n)) continue;
          if (dx != 0 && dy != 0 &&
              (grid.blocked(Cell{c.x + dx, c.y}) || grid.blocked(Cell{c.x, c.y + dy}))) {
            continue;
          }
          const double nd = dist[i] + std::sqrt(static_cast<double>(dx * dx + dy * dy));
          if (nd < dist[grid.index(n)] - 1e-12) {
            dist[grid.index(n)] = nd;
            changed = true;
          }
        }
      }
    }
  }
  return dist[grid.index(goal)];
}

TEST(ThetaStar, OpenGridGivesTheStraightSegment) {
  const Grid grid = gridFromRows({
      "..........",
      "..........",
      "..........",
      "..........",
      "..........",
  });
  const Vec2 start(0.3, 0.7);
  const Vec2 goal(8.6, 4.2);
  const auto path = thetaStarPath(grid, start, goal, 0.3);
  ASSERT_TRUE(path.has_value());
  ASSERT_EQ(path->size(), 2u);
  EXPECT_EQ(path->front(), start);
  EXPECT_EQ(path->back(), goal);
}

TEST(ThetaStar, SameCellGivesStartAndGoal) {
  const Grid grid = gridFromRows({"...", "..."});
  const auto path = thetaStarPath(grid, Vec2(1.1, 1.2), Vec2(1.8, 1.9), 0.3);
  ASSERT_TRUE(path.has_value());
  EXPECT_EQ(*path, (std::vector<Vec2>{Vec2(1.1, 1.2), Vec2(1.8, 1.9)}));
}

TEST(ThetaStar, BendsAroundAWallWithVisibleLegs) {
  const Grid grid = gridFromRows({
      "..........",
      "....@.....",
      "....@.....",
      "....@.....",
      "....@.....",
      "..........",
  });
  const Cell startCell{1, 4};
  const Cell goalCell{8, 1};
  const auto path = thetaStarPath(grid, grid.centre(startCell), grid.centre(goalCell), 0.3);
  ASSERT_TRUE(path.has_value());
  EXPECT_GE(path->size(), 3u);
  for (std::size_t i = 1; i < path->size(); ++i) {
    EXPECT_TRUE(lineOfSight(grid, (*path)[i - 1], (*path)[i], 0.3)) << "leg " << i;
  }
  const double length = pathLength(*path);
  EXPECT_LE(length, eightConnectedLength(grid, startCell, goalCell) + 1e-9);
  EXPECT_GE(length, (grid.centre(goalCell) - grid.centre(startCell)).norm() - 1e-9);
}

TEST(ThetaStar, RandomMapsGiveVisibleLegsNoLongerThanGridPaths) {
  std::mt19937 rng(99);
  int found = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const double cellSize = trial % 2 == 0 ? 1.0 : 0.5;
    const double radius = (trial % 3 == 0 ? 0.5 : 0.3) * cellSize;
    const Grid grid = randomGrid(rng, 20, 14, 0.25, cellSize);
    std::uniform_int_distribution<int> ux(0, grid.width() - 1);
    std::uniform_int_distribution<int> uy(0, grid.height() - 1);
    const Cell startCell{ux(rng), uy(rng)};
    const Cell goalCell{ux(rng), uy(rng)};
    if (grid.blocked(startCell) || grid.blocked(goalCell) || startCell == goalCell) continue;
    const auto path = thetaStarPath(grid, grid.centre(startCell), grid.centre(goalCell), radius);
    const double reference = eightConnectedLength(grid, startCell, goalCell) * cellSize;
    if (std::isinf(reference)) {
      EXPECT_FALSE(path.has_value()) << "trial " << trial;
      continue;
    }
    ASSERT_TRUE(path.has_value()) << "trial " << trial;
    ++found;
    for (std::size_t i = 1; i < path->size(); ++i) {
      EXPECT_TRUE(lineOfSight(grid, (*path)[i - 1], (*path)[i], radius))
          << "trial " << trial << " leg " << i;
    }
    const double length = pathLength(*path);
    EXPECT_LE(length, reference + 1e-9) << "trial " << trial;
    EXPECT_GE(length, (grid.centre(goalCell) - grid.centre(startCell)).norm() - 1e-9);
  }
  EXPECT_GT(found, 20);
}

// Lazy Theta* tests line of sight once per expanded cell; its legs must still all be visible,
// and on these maps it is never more than a few percent longer than Theta*.
TEST(ThetaStar, LazySightTestsGiveVisibleLegsAboutAsShort) {
  std::mt19937 rng(7);
  int compared = 0;
  double eagerTotal = 0.0;
  double lazyTotal = 0.0;
  for (int trial = 0; trial < 60; ++trial) {
    const double radius = trial % 3 == 0 ? 0.5 : 0.4;
    const Grid grid = randomGrid(rng, 24, 16, 0.2);
    std::uniform_int_distribution<int> ux(0, grid.width() - 1);
    std::uniform_int_distribution<int> uy(0, grid.height() - 1);
    const Cell startCell{ux(rng), uy(rng)};
    const Cell goalCell{ux(rng), uy(rng)};
    if (grid.blocked(startCell) || grid.blocked(goalCell) || startCell == goalCell) continue;
    const Vec2 from = grid.centre(startCell);
    const Vec2 to = grid.centre(goalCell);
    const auto eager = thetaStarPath(grid, from, to, radius);
    const auto lazy = thetaStarPath(grid, from, to, radius, SightTests::kLazy);
    ASSERT_EQ(eager.has_value(), lazy.has_value()) << "trial " << trial;
    if (!lazy) continue;
    ++compared;
    for (std::size_t i = 1; i < lazy->size(); ++i) {
      EXPECT_TRUE(lineOfSight(grid, (*lazy)[i - 1], (*lazy)[i], radius))
          << "trial " << trial << " leg " << i;
    }
    EXPECT_LE(pathLength(*lazy), eightConnectedLength(grid, startCell, goalCell) + 1e-9);
    eagerTotal += pathLength(*eager);
    lazyTotal += pathLength(*lazy);
  }
  EXPECT_GT(compared, 20);
  EXPECT_LT(lazyTotal, 1.02 * eagerTotal);
}

TEST(ThetaStar, UnreachableOrBlockedGoalGivesNothing) {
  const Grid grid = gridFromRows({
      "...@...",
      "...@.@.",
      "...@@@.",
  });
  EXPECT_FALSE(thetaStarPath(grid, Vec2(0.5, 0.5), Vec2(4.5, 1.5), 0.3).has_value());
  EXPECT_FALSE(thetaStarPath(grid, Vec2(0.5, 0.5), Vec2(3.5, 1.5), 0.3).has_value());
  EXPECT_FALSE(thetaStarPath(grid, Vec2(0.5, 0.5), Vec2(9.5, 1.5), 0.3).has_value());
  EXPECT_FALSE(thetaStarPath(grid, Vec2(3.5, 0.5), Vec2(0.5, 1.5), 0.3).has_value());
}

TEST(ThetaStar, HandlesABenchmarkSizedMap) {
  std::mt19937 rng(5);
  Grid grid = randomGrid(rng, 321, 123, 0.2);
  std::vector<std::uint8_t> blocked(grid.cellCount());
  for (int i = 0; i < grid.cellCount(); ++i) blocked[i] = grid.blocked(grid.cellOf(i)) ? 1 : 0;
  // Clear the corners so both ends are surely free; the random scatter leaves the rest open.
  for (int y = 0; y < 3; ++y) {
    for (int x = 0; x < 3; ++x) {
      blocked[grid.index(Cell{x, y})] = 0;
      blocked[grid.index(Cell{320 - x, 122 - y})] = 0;
    }
  }
  grid = Grid(321, 123, std::move(blocked));
  const auto path = thetaStarPath(grid, Vec2(0.5, 0.5), Vec2(320.5, 122.5), 0.3);
  ASSERT_TRUE(path.has_value());
  for (std::size_t i = 1; i < path->size(); ++i) {
    EXPECT_TRUE(lineOfSight(grid, (*path)[i - 1], (*path)[i], 0.3));
  }
  EXPECT_LE(pathLength(*path), eightConnectedLength(grid, Cell{0, 0}, Cell{320, 122}) + 1e-9);
}

}  // namespace
}  // namespace corca
