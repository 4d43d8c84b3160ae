#include <gtest/gtest.h>

#include <set>
#include <vector>

#include "common/mapf/lacam.h"
#include "common/mapf/mapf_graph.h"
#include "tests/unit/test_grids.h"

namespace corca::mapf {
namespace {

using test::gridFromRows;

// Consecutive configurations are one valid synchronous step apart.
void expectValidSequence(const MapfGraph& graph, const LacamResult& result,
                         const std::vector<int>& starts, const std::vector<int>& goals) {
  ASSERT_TRUE(result.solved);
  ASSERT_FALSE(result.configs.empty());
  EXPECT_EQ(result.configs.front(), starts);
  EXPECT_EQ(result.configs.back(), goals);
  for (std::size_t t = 0; t + 1 < result.configs.size(); ++t) {
    const auto& from = result.configs[t];
    const auto& to = result.configs[t + 1];
    std::set<int> taken;
    for (std::size_t i = 0; i < from.size(); ++i) {
      EXPECT_TRUE(from[i] == to[i] || graph.adjacent(from[i], to[i]));
      EXPECT_TRUE(taken.insert(to[i]).second) << "vertex conflict at time " << t + 1;
      for (std::size_t j = 0; j < from.size(); ++j) {
        if (i != j && from[i] != to[i]) {
          EXPECT_FALSE(from[i] == to[j] && to[i] == from[j]);
        }
      }
    }
  }
}

TEST(MapfLacam, SwapsTwoAgentsInACorridorUsingASidePocket) {
  const Grid grid = gridFromRows({
      "@@.@@",
      ".....",
  });
  const MapfGraph graph(grid);
  const std::vector<int> starts = test::cellIds(grid, {{0, 1}, {4, 1}});
  const std::vector<int> goals = test::cellIds(grid, {{4, 1}, {0, 1}});
  const DistanceTables dist(graph, goals);
  const LacamResult result = solveLacam(graph, dist, starts, goals, 10000, 1);
  expectValidSequence(graph, result, starts, goals);
  EXPECT_GE(result.nodes, 1);
}

TEST(MapfLacam, LetsAnAgentThroughAnotherOnesGoal) {
  // Agent 1 is already home in the middle of the corridor; agent 0 must pass it, so agent 1
  // has to dodge into the pocket and come back.
  const Grid grid = gridFromRows({
      "@@.@@@",
      "......",
  });
  const MapfGraph graph(grid);
  const std::vector<int> starts = test::cellIds(grid, {{0, 1}, {2, 1}});
  const std::vector<int> goals = test::cellIds(grid, {{5, 1}, {2, 1}});
  const DistanceTables dist(graph, goals);
  const LacamResult result = solveLacam(graph, dist, starts, goals, 10000, 1);
  expectValidSequence(graph, result, starts, goals);
}

TEST(MapfLacam, StartAtGoalIsSolvedAtOnce) {
  const Grid grid = gridFromRows({"..."});
  const MapfGraph graph(grid);
  const std::vector<int> starts = test::cellIds(grid, {{0, 0}, {2, 0}});
  const DistanceTables dist(graph, starts);
  const LacamResult result = solveLacam(graph, dist, starts, starts, 10, 1);
  expectValidSequence(graph, result, starts, starts);
  EXPECT_EQ(result.configs.size(), 1U);
  EXPECT_EQ(result.nodes, 1);
}

TEST(MapfLacam, ProvesAPureCorridorSwapImpossible) {
  const Grid grid = gridFromRows({"...."});
  const MapfGraph graph(grid);
  const std::vector<int> starts = test::cellIds(grid, {{0, 0}, {3, 0}});
  const std::vector<int> goals = test::cellIds(grid, {{3, 0}, {0, 0}});
  const DistanceTables dist(graph, goals);
  const LacamResult result = solveLacam(graph, dist, starts, goals, 100000, 1);
  EXPECT_FALSE(result.solved);
  EXPECT_TRUE(result.exhausted);
  EXPECT_TRUE(result.configs.empty());
}

TEST(MapfLacam, StopsAtTheNodeBudget) {
  std::vector<std::string> rows(6, std::string(6, '.'));
  const Grid grid = gridFromRows(rows);
  const MapfGraph graph(grid);
  // Everyone shifts one place around the border: needs several steps, far more than 2 nodes.
  std::vector<Cell> ring;
  for (int x = 0; x < 5; ++x) ring.push_back({x, 0});
  for (int y = 0; y < 5; ++y) ring.push_back({5, y});
  for (int x = 5; x > 0; --x) ring.push_back({x, 5});
  for (int y = 5; y > 0; --y) ring.push_back({0, y});
  std::vector<Cell> goalCells;
  for (std::size_t i = 0; i < ring.size(); ++i) goalCells.push_back(ring[(i + 10) % ring.size()]);
  const std::vector<int> starts = test::cellIds(grid, ring);
  const std::vector<int> goals = test::cellIds(grid, goalCells);
  const DistanceTables dist(graph, goals);
  const LacamResult result = solveLacam(graph, dist, starts, goals, 2, 1);
  EXPECT_FALSE(result.solved);
  EXPECT_FALSE(result.exhausted);
  EXPECT_LE(result.nodes, 2);
}

TEST(MapfLacam, SameSeedSameSolution) {
  std::vector<std::string> rows(8, std::string(8, '.'));
  rows[3] = "..@@@@..";
  const Grid grid = gridFromRows(rows);
  const MapfGraph graph(grid);
  std::vector<Cell> s;
  std::vector<Cell> g;
  for (int i = 0; i < 8; ++i) {
    s.push_back({i, 0});
    g.push_back({7 - i, 7});
  }
  const std::vector<int> starts = test::cellIds(grid, s);
  const std::vector<int> goals = test::cellIds(grid, g);
  const DistanceTables dist(graph, goals);
  const LacamResult a = solveLacam(graph, dist, starts, goals, 10000, 42);
  const LacamResult b = solveLacam(graph, dist, starts, goals, 10000, 42);
  expectValidSequence(graph, a, starts, goals);
  EXPECT_EQ(a.configs, b.configs);
  EXPECT_EQ(a.nodes, b.nodes);
}

}  // namespace
}  // namespace corca::mapf
