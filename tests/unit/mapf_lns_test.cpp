#include <gtest/gtest.h>

#include <vector>

#include "common/mapf/conflicts.h"
#include "common/mapf/lacam.h"
#include "common/mapf/lns.h"
#include "common/mapf/mapf_graph.h"
#include "common/random/splitmix64.h"
#include "tests/unit/test_grids.h"

namespace corca::mapf {
namespace {

std::int64_t sumOfCosts(const std::vector<std::vector<int>>& paths) {
  std::int64_t sum = 0;
  for (const auto& p : paths) sum += static_cast<std::int64_t>(p.size()) - 1;
  return sum;
}

std::vector<std::vector<Cell>> toCells(const Grid& grid, const std::vector<std::vector<int>>& p) {
  std::vector<std::vector<Cell>> out(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (int v : p[i]) out[i].push_back(grid.cellOf(v));
  }
  return out;
}

// A crowded open room: LaCAM's first solution leaves a lot for the LNS to gain.
struct Instance {
  Grid grid = test::gridFromRows(std::vector<std::string>(10, std::string(10, '.')));
  MapfGraph graph{grid};
  std::vector<int> starts;
  std::vector<int> goals;
  std::vector<std::vector<int>> paths;

  explicit Instance(int agents) {
    std::vector<int> cells(static_cast<std::size_t>(grid.cellCount()));
    for (int v = 0; v < grid.cellCount(); ++v) cells[static_cast<std::size_t>(v)] = v;
    SplitMix64 rng(9);
    rng.shuffle(cells);
    starts.assign(cells.begin(), cells.begin() + agents);
    rng.shuffle(cells);
    goals.assign(cells.begin(), cells.begin() + agents);
  }

  void solve(const DistanceTables& dist) {
    const LacamResult lacam = solveLacam(graph, dist, starts, goals, 100000, 3);
    ASSERT_TRUE(lacam.solved);
    paths.assign(starts.size(), {});
    for (std::size_t i = 0; i < starts.size(); ++i) {
      std::size_t last = lacam.configs.size() - 1;
      while (last > 0 && lacam.configs[last - 1][i] == goals[i]) --last;
      for (std::size_t t = 0; t <= last; ++t) paths[i].push_back(lacam.configs[t][i]);
    }
  }
};

TEST(MapfLns, ImprovesWithoutEverBreakingTheSolution) {
  Instance inst(40);
  const DistanceTables dist(inst.graph, inst.goals);
  inst.solve(dist);
  ASSERT_EQ(findConflict(toCells(inst.grid, inst.paths)), std::nullopt);
  const std::int64_t before = sumOfCosts(inst.paths);

  LnsOptions options;
  options.iterations = 300;
  options.maxExpansions = 10000000;
  const LnsStats stats = improveByLns(inst.graph, dist, inst.paths, options);
  EXPECT_LE(stats.iterations, 300);
  EXPECT_GT(stats.accepted, 0);
  const std::int64_t after = sumOfCosts(inst.paths);
  EXPECT_LT(after, before);
  EXPECT_EQ(findConflict(toCells(inst.grid, inst.paths)), std::nullopt);
  std::int64_t shortest = 0;
  for (std::size_t i = 0; i < inst.paths.size(); ++i) {
    const auto& p = inst.paths[i];
    ASSERT_FALSE(p.empty());
    EXPECT_EQ(p.front(), inst.starts[i]);
    EXPECT_EQ(p.back(), inst.goals[i]);
    if (p.size() >= 2) {
      EXPECT_NE(p[p.size() - 2], p.back()) << "trailing wait, agent " << i;
    }
    for (std::size_t t = 0; t + 1 < p.size(); ++t) {
      EXPECT_TRUE(p[t] == p[t + 1] || inst.graph.adjacent(p[t], p[t + 1]));
    }
    shortest += dist.dist(static_cast<int>(i), inst.starts[i]);
  }
  EXPECT_GE(after, shortest);
}

TEST(MapfLns, StopsWhenEveryoneTravelsTheirShortestPath) {
  Instance inst(3);
  const DistanceTables dist(inst.graph, inst.goals);
  // Three agents in a 10x10 room: LNS reaches the lower bound quickly, then has nothing to do.
  inst.solve(dist);
  LnsOptions options;
  options.iterations = 1000000;
  options.maxExpansions = 100000000;
  const LnsStats stats = improveByLns(inst.graph, dist, inst.paths, options);
  std::int64_t shortest = 0;
  for (std::size_t i = 0; i < inst.paths.size(); ++i) {
    shortest += dist.dist(static_cast<int>(i), inst.starts[i]);
  }
  EXPECT_EQ(sumOfCosts(inst.paths), shortest);
  EXPECT_LT(stats.iterations, 1000000);
}

TEST(MapfLns, RespectsTheExpansionBudgetAndIsDeterministic) {
  Instance inst(40);
  const DistanceTables dist(inst.graph, inst.goals);
  inst.solve(dist);
  const auto original = inst.paths;
  LnsOptions options;
  options.iterations = 1000000;
  options.maxExpansions = 5000;
  const LnsStats first = improveByLns(inst.graph, dist, inst.paths, options);
  // Each search is capped by what is left, so the budget is never overrun.
  EXPECT_LE(first.expansions, 5000);
  EXPECT_GT(first.expansions, 0);
  EXPECT_LT(first.iterations, 1000000);
  auto again = original;
  const LnsStats second = improveByLns(inst.graph, dist, again, options);
  EXPECT_EQ(again, inst.paths);
  EXPECT_EQ(second.iterations, first.iterations);
  EXPECT_EQ(second.expansions, first.expansions);
}

}  // namespace
}  // namespace corca::mapf
