#include <gtest/gtest.h>

#include <random>
#include <set>
#include <vector>

#include "common/mapf/mapf_graph.h"
#include "common/mapf/pibt.h"
#include "common/planning/grid_search.h"
#include "tests/unit/test_grids.h"

namespace corca::mapf {
namespace {

using test::gridFromRows;

// A valid step: everyone stays or moves to a neighbour, no two share a vertex, no two swap.
void expectValidStep(const MapfGraph& graph, const std::vector<int>& from,
                     const std::vector<int>& to) {
  ASSERT_EQ(from.size(), to.size());
  std::set<int> taken;
  for (std::size_t i = 0; i < from.size(); ++i) {
    EXPECT_TRUE(from[i] == to[i] || graph.adjacent(from[i], to[i])) << "agent " << i;
    EXPECT_TRUE(taken.insert(to[i]).second) << "vertex conflict at " << to[i];
    for (std::size_t j = 0; j < from.size(); ++j) {
      if (i != j && from[i] != to[i]) {
        EXPECT_FALSE(from[i] == to[j] && to[i] == from[j]) << "swap " << i << " " << j;
      }
    }
  }
}

TEST(MapfDistanceTables, MatchBfsDistances) {
  std::mt19937 rng(7);
  const Grid grid = test::randomGrid(rng, 17, 13, 0.3);
  const MapfGraph graph(grid);
  std::vector<int> goals;
  for (int v = 0; v < grid.cellCount(); v += 5) goals.push_back(v);
  goals.push_back(goals.front());  // a shared goal shares its table
  const DistanceTables dist(graph, goals);
  for (std::size_t i = 0; i < goals.size(); ++i) {
    EXPECT_EQ(dist.table(static_cast<int>(i)), bfsDistances(grid, grid.cellOf(goals[i])));
  }
  EXPECT_EQ(&dist.table(0), &dist.table(static_cast<int>(goals.size()) - 1));
}

TEST(MapfPibt, StepsEveryoneTowardsTheirGoals) {
  const Grid grid = gridFromRows({
      ".....",
      ".....",
      ".....",
  });
  const MapfGraph graph(grid);
  const std::vector<int> goals = test::cellIds(grid, {{4, 0}, {0, 2}, {4, 2}});
  const std::vector<int> from = test::cellIds(grid, {{0, 0}, {4, 0}, {2, 1}});
  const DistanceTables dist(graph, goals);
  Pibt pibt(graph, dist);
  SplitMix64 rng(3);
  std::vector<int> to;
  ASSERT_TRUE(pibt.generate(from, {0, 1, 2}, {}, rng, to));
  expectValidStep(graph, from, to);
  for (std::size_t i = 0; i < from.size(); ++i) {
    EXPECT_LT(dist.dist(static_cast<int>(i), to[i]), dist.dist(static_cast<int>(i), from[i]));
  }
}

TEST(MapfPibt, PushesLowerPriorityAgentsOutOfTheWay) {
  // Agent 0 needs the cell of agent 1, which sits at its own goal in a corridor.
  const Grid grid = gridFromRows({"....."});
  const MapfGraph graph(grid);
  const std::vector<int> goals = test::cellIds(grid, {{4, 0}, {2, 0}});
  const std::vector<int> from = test::cellIds(grid, {{1, 0}, {2, 0}});
  const DistanceTables dist(graph, goals);
  Pibt pibt(graph, dist);
  SplitMix64 rng(1);
  std::vector<int> to;
  ASSERT_TRUE(pibt.generate(from, {0, 1}, {}, rng, to));
  expectValidStep(graph, from, to);
  EXPECT_EQ(to, test::cellIds(grid, {{2, 0}, {3, 0}}));
}

TEST(MapfPibt, HonoursConstraintsAndRejectsContradictions) {
  const Grid grid = gridFromRows({
      "...",
      "...",
  });
  const MapfGraph graph(grid);
  const std::vector<int> goals = test::cellIds(grid, {{2, 0}, {0, 0}});
  const std::vector<int> from = test::cellIds(grid, {{0, 0}, {2, 0}});
  const DistanceTables dist(graph, goals);
  Pibt pibt(graph, dist);
  SplitMix64 rng(1);
  std::vector<int> to;
  const int down = grid.index({0, 1});
  ASSERT_TRUE(pibt.generate(from, {0, 1}, {{0, down}}, rng, to));
  expectValidStep(graph, from, to);
  EXPECT_EQ(to[0], down);

  const int middle = grid.index({1, 0});
  EXPECT_FALSE(pibt.generate(from, {0, 1}, {{0, middle}, {1, middle}}, rng, to));
  // The generator is reusable after a failure.
  ASSERT_TRUE(pibt.generate(from, {1, 0}, {}, rng, to));
  expectValidStep(graph, from, to);
}

TEST(MapfPibt, RandomStepsAreAlwaysValid) {
  std::mt19937 gen(11);
  const Grid grid = test::randomGrid(gen, 12, 12, 0.2);
  const MapfGraph graph(grid);
  // Only the cells connected to the first free one, so every goal is reachable.
  int first = 0;
  while (!graph.free(first)) ++first;
  const std::vector<int> reach = bfsDistances(grid, grid.cellOf(first));
  std::vector<int> cells;
  for (int v = 0; v < grid.cellCount(); ++v) {
    if (reach[v] != kUnreachable) cells.push_back(v);
  }
  SplitMix64 rng(5);
  rng.shuffle(cells);
  const std::size_t n = cells.size() / 2;
  std::vector<int> from(cells.begin(), cells.begin() + static_cast<std::ptrdiff_t>(n));
  std::vector<int> goals(cells.end() - static_cast<std::ptrdiff_t>(n), cells.end());
  const DistanceTables dist(graph, goals);
  Pibt pibt(graph, dist);
  std::vector<int> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = static_cast<int>(i);
  for (int step = 0; step < 50; ++step) {
    std::vector<int> to;
    if (!pibt.generate(from, order, {}, rng, to)) continue;  // a failed step changes nothing
    expectValidStep(graph, from, to);
    from = to;
    rng.shuffle(order);
  }
}

}  // namespace
}  // namespace corca::mapf
