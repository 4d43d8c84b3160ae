#include <gtest/gtest.h>

#include <cstdlib>
#include <vector>

#include "common/mapf/conflicts.h"
#include "common/mapf/lacam.h"
#include "common/mapf/lns.h"
#include "common/mapf/mapf_graph.h"
#include "common/mapf/path_shape.h"
#include "common/mapf/reservation_table.h"
#include "common/mapf/sipp.h"
#include "tests/unit/test_grids.h"

namespace corca::mapf {
namespace {

using test::gridFromRows;

// How far a path strays from the diagonal x = y, in cells.
int widestStrayFromDiagonal(const Grid& grid, const std::vector<int>& path) {
  int widest = 0;
  for (int v : path) widest = std::max(widest, std::abs(grid.cellOf(v).x - grid.cellOf(v).y));
  return widest;
}

TEST(MapfPathShape, OffsetIsTheDistanceToTheNearestLeg) {
  const std::vector<Vec2> shape = {Vec2(0, 0), Vec2(4, 0), Vec2(4, 4)};
  EXPECT_DOUBLE_EQ(offsetFromShape(shape, Vec2(2, 1)), 1.0);
  EXPECT_DOUBLE_EQ(offsetFromShape(shape, Vec2(5, 2)), 1.0);
  EXPECT_DOUBLE_EQ(offsetFromShape(shape, Vec2(-3, -4)), 5.0);  // beyond the first point
  EXPECT_DOUBLE_EQ(offsetFromShape(shape, Vec2(4, 2)), 0.0);
  EXPECT_DOUBLE_EQ(offsetFromShape({}, Vec2(7, 7)), 0.0);  // no shape, no preference
}

TEST(MapfPathShape, AnyAngleShapesAreThetaStarPathsPerAgent) {
  // Agent 1's goal is walled off: it has no path, so no preference either.
  const Grid grid = gridFromRows({"......", "......", "......", "....@@", "....@."});
  const auto shapes = anyAngleShapes(grid, {{0, 0}, {0, 4}}, {{5, 2}, {5, 4}}, 0.4);
  ASSERT_EQ(shapes.size(), 2U);
  ASSERT_GE(shapes[0].size(), 2U);
  EXPECT_EQ(shapes[0].front(), grid.centre({0, 0}));
  EXPECT_EQ(shapes[0].back(), grid.centre({5, 2}));
  EXPECT_TRUE(shapes[1].empty());
}

TEST(MapfSipp, OfEquallyShortPathsTakesTheOneNearestTheShape) {
  const Grid grid = gridFromRows(std::vector<std::string>(8, std::string(8, '.')));
  const MapfGraph graph(grid);
  const int start = grid.index({0, 0});
  const int goal = grid.index({7, 7});
  const DistanceTables dist(graph, {goal});
  const ReservationTable table(grid.cellCount());
  Sipp sipp(graph);

  // Without a shape the fixed tie-breaks settle on one corner of the square: an L that string
  // pulling cannot cut, as both legs hug the map's edge.
  const SippResult plain = sipp.plan(table, dist.table(0), start, goal, 100, 10000);
  ASSERT_TRUE(plain.found);
  EXPECT_GE(widestStrayFromDiagonal(grid, plain.path), 4);

  const std::vector<Vec2> diagonal = {grid.centre({0, 0}), grid.centre({7, 7})};
  const SippResult shaped = sipp.plan(table, dist.table(0), start, goal, 100, 10000, diagonal);
  ASSERT_TRUE(shaped.found);
  EXPECT_EQ(shaped.path.size(), plain.path.size());          // just as short
  EXPECT_LE(widestStrayFromDiagonal(grid, shaped.path), 1);  // a staircase along the diagonal
}

TEST(MapfLns, ReshapingKeepsTheSolutionAndItsCost) {
  const Grid grid = gridFromRows(std::vector<std::string>(10, std::string(10, '.')));
  const MapfGraph graph(grid);
  std::vector<int> starts;
  std::vector<int> goals;
  for (int i = 0; i < 10; ++i) {
    starts.push_back(grid.index({i, 0}));
    goals.push_back(grid.index({9 - i, 9}));
  }
  const DistanceTables dist(graph, goals);
  const LacamResult lacam = solveLacam(graph, dist, starts, goals, 100000, 3);
  ASSERT_TRUE(lacam.solved);
  std::vector<std::vector<int>> paths(starts.size());
  for (std::size_t i = 0; i < starts.size(); ++i) {
    std::size_t last = lacam.configs.size() - 1;
    while (last > 0 && lacam.configs[last - 1][i] == goals[i]) --last;
    for (std::size_t t = 0; t <= last; ++t) paths[i].push_back(lacam.configs[t][i]);
  }
  LnsOptions options;
  options.iterations = 0;  // the reshaping pass alone
  std::vector<std::vector<int>> plain = paths;
  const LnsStats none = improveByLns(graph, dist, plain, options);
  EXPECT_EQ(none.reshaped, 0);
  EXPECT_EQ(plain, paths);

  std::vector<Cell> startCells;
  std::vector<Cell> goalCells;
  for (std::size_t i = 0; i < starts.size(); ++i) {
    startCells.push_back(grid.cellOf(starts[i]));
    goalCells.push_back(grid.cellOf(goals[i]));
  }
  const auto shapes = anyAngleShapes(grid, startCells, goalCells, 0.4);
  std::vector<std::vector<int>> shaped = paths;
  const LnsStats stats = improveByLns(graph, dist, shaped, options, shapes);
  EXPECT_GT(stats.reshaped, 0);
  std::int64_t before = 0;
  std::int64_t after = 0;
  std::vector<std::vector<Cell>> cells(shaped.size());
  for (std::size_t i = 0; i < shaped.size(); ++i) {
    before += static_cast<std::int64_t>(paths[i].size());
    after += static_cast<std::int64_t>(shaped[i].size());
    EXPECT_EQ(shaped[i].front(), starts[i]);
    EXPECT_EQ(shaped[i].back(), goals[i]);
    for (int v : shaped[i]) cells[i].push_back(grid.cellOf(v));
  }
  EXPECT_LE(after, before);
  EXPECT_EQ(findConflict(cells), std::nullopt) << *findConflict(cells);

  std::vector<std::vector<int>> again = paths;
  improveByLns(graph, dist, again, options, shapes);
  EXPECT_EQ(again, shaped);
}

}  // namespace
}  // namespace corca::mapf
