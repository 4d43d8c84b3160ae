#include <gtest/gtest.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "common/mapf/guidance_planner.h"
#include "common/planning/grid_search.h"
#include "common/planning/string_pull.h"
#include "common/planning/theta_star.h"
#include "io/map_files.h"
#include "tests/unit/test_grids.h"

namespace corca {
namespace {

using test::gridFromRows;

bool adjacent(Cell a, Cell b) {
  return std::abs(a.x - b.x) + std::abs(a.y - b.y) == 1;
}

// Everything planGuidance promises for a solved instance.
void expectValidSolution(const Grid& grid, const std::vector<Cell>& starts,
                         const std::vector<Cell>& goals, const GuidanceResult& r) {
  ASSERT_TRUE(r.solved) << r.failure;
  EXPECT_TRUE(r.failure.empty());
  ASSERT_EQ(r.paths.size(), starts.size());
  EXPECT_EQ(findConflict(r.paths), std::nullopt) << *findConflict(r.paths);
  std::int64_t soc = 0;
  std::int64_t shortest = 0;
  for (std::size_t i = 0; i < starts.size(); ++i) {
    const auto& p = r.paths[i];
    ASSERT_FALSE(p.empty());
    EXPECT_EQ(p.front(), starts[i]) << "agent " << i;
    EXPECT_EQ(p.back(), goals[i]) << "agent " << i;
    if (p.size() >= 2) {
      EXPECT_NE(p[p.size() - 2], p.back()) << "trailing wait, agent " << i;
    }
    for (std::size_t t = 0; t < p.size(); ++t) {
      EXPECT_TRUE(grid.free(p[t])) << "agent " << i << " time " << t;
      if (t + 1 < p.size()) {
        EXPECT_TRUE(p[t] == p[t + 1] || adjacent(p[t], p[t + 1])) << "agent " << i << " t " << t;
      }
    }
    soc += static_cast<std::int64_t>(p.size()) - 1;
    shortest += bfsDistances(grid, goals[i])[grid.index(starts[i])];
  }
  EXPECT_EQ(r.sumOfCosts, soc);
  EXPECT_EQ(r.sumOfShortest, shortest);
  EXPECT_GE(r.sumOfCosts, r.sumOfShortest);
  EXPECT_GE(r.lacamNodes, 1);
}

TEST(MapfGuidance, SwapsInACorridorThroughASidePocket) {
  const Grid grid = gridFromRows({
      "@@@.@@@",
      ".......",
  });
  const std::vector<Cell> starts = {{0, 1}, {6, 1}};
  const std::vector<Cell> goals = {{6, 1}, {0, 1}};
  const GuidanceResult r = planGuidance(grid, starts, goals, GuidanceOptions{});
  expectValidSolution(grid, starts, goals, r);
  // One of them must wait in the pocket: two extra steps for it, at best.
  EXPECT_GE(r.sumOfCosts, r.sumOfShortest + 2);
}

TEST(MapfGuidance, PassesAnAgentThatIsAlreadyHome) {
  // Agent 1 starts on its goal in the corridor that agent 0 must run through.
  const Grid grid = gridFromRows({
      "@.@@@",
      ".....",
  });
  const std::vector<Cell> starts = {{0, 1}, {2, 1}};
  const std::vector<Cell> goals = {{4, 1}, {2, 1}};
  const GuidanceResult r = planGuidance(grid, starts, goals, GuidanceOptions{});
  expectValidSolution(grid, starts, goals, r);
}

TEST(MapfGuidance, RotatesAFullRing) {
  // Twelve of the sixteen ring cells taken, everyone going halfway round.
  const Grid grid = gridFromRows({
      ".....",
      ".@@@.",
      ".@@@.",
      ".@@@.",
      ".....",
  });
  std::vector<Cell> ring;
  for (int x = 0; x < 4; ++x) ring.push_back({x, 0});
  for (int y = 0; y < 4; ++y) ring.push_back({4, y});
  for (int x = 4; x > 0; --x) ring.push_back({x, 4});
  for (int y = 4; y > 0; --y) ring.push_back({0, y});
  std::vector<Cell> starts;
  std::vector<Cell> goals;
  for (std::size_t i = 0; i < 12; ++i) {
    starts.push_back(ring[i]);
    goals.push_back(ring[(i + 8) % ring.size()]);
  }
  const GuidanceResult r = planGuidance(grid, starts, goals, GuidanceOptions{});
  expectValidSolution(grid, starts, goals, r);
}

TEST(MapfGuidance, StartsOnGoalsCostNothing) {
  const Grid grid = gridFromRows({"...", "..."});
  const std::vector<Cell> cells = {{0, 0}, {2, 1}};
  const GuidanceResult r = planGuidance(grid, cells, cells, GuidanceOptions{});
  expectValidSolution(grid, cells, cells, r);
  EXPECT_EQ(r.sumOfCosts, 0);
  EXPECT_EQ(r.paths[0].size(), 1U);
  const GuidanceResult none = planGuidance(grid, {}, {}, GuidanceOptions{});
  EXPECT_TRUE(none.solved);
  EXPECT_TRUE(none.paths.empty());
}

TEST(MapfGuidance, ReportsInvalidInputsWithoutCrashing) {
  const Grid grid = gridFromRows({
      "..@.",
      "..@.",
  });
  const auto expectFailure = [&](const std::vector<Cell>& s, const std::vector<Cell>& g,
                                 const std::string& needle) {
    const GuidanceResult r = planGuidance(grid, s, g, GuidanceOptions{});
    EXPECT_FALSE(r.solved);
    EXPECT_NE(r.failure.find(needle), std::string::npos) << r.failure;
    EXPECT_EQ(r.paths.size(), s.size());
    for (std::size_t i = 0; i < r.paths.size(); ++i) {
      ASSERT_FALSE(r.paths[i].empty());
      EXPECT_EQ(r.paths[i].front(), s[i]);
    }
  };
  expectFailure({{0, 0}}, {{3, 0}}, "cannot reach");
  expectFailure({{0, 0}, {0, 0}}, {{1, 0}, {1, 1}}, "shares its start");
  expectFailure({{0, 0}, {0, 1}}, {{1, 0}, {1, 0}}, "shares its goal");
  expectFailure({{2, 0}}, {{1, 0}}, "blocked");
  expectFailure({{0, 0}, {1, 1}}, {{1, 0}}, "2 starts but 1 goals");

  // Where LaCAM gives up, each agent gets its own shortest path instead.
  const Grid corridor = gridFromRows({"...."});
  const std::vector<Cell> s = {{0, 0}, {3, 0}};
  const std::vector<Cell> g = {{3, 0}, {0, 0}};
  const GuidanceResult r = planGuidance(corridor, s, g, GuidanceOptions{});
  EXPECT_FALSE(r.solved);
  EXPECT_NE(r.failure.find("unsolvable"), std::string::npos) << r.failure;
  ASSERT_EQ(r.paths.size(), 2U);
  EXPECT_EQ(r.paths[0], (std::vector<Cell>{{0, 0}, {1, 0}, {2, 0}, {3, 0}}));
  EXPECT_EQ(r.sumOfShortest, 6);
}

struct Benchmark {
  Grid grid;
  std::vector<Cell> starts;
  std::vector<Cell> goals;
};

Benchmark loadBenchmark(const std::string& map, const std::string& scen, std::size_t agents) {
  Benchmark b{io::loadMapFile(test::kDataDir + "maps/" + map, 1.0), {}, {}};
  const Scenario scenario = io::loadScenarioFile(test::kDataDir + "scens/" + scen, 1.0);
  for (std::size_t i = 0; i < agents && i < scenario.agents.size(); ++i) {
    b.starts.push_back(b.grid.cellAt(scenario.agents[i].start));
    b.goals.push_back(b.grid.cellAt(scenario.agents[i].goal));
  }
  return b;
}

TEST(MapfGuidance, SolvesAHundredAgentsOnRandom64AndLnsOnlyHelps) {
  const Benchmark b = loadBenchmark("random-64-64-10.map", "random-64-64-10-random-1.scen", 100);
  ASSERT_EQ(b.starts.size(), 100U);
  GuidanceOptions lacamOnly;
  lacamOnly.lnsIterations = 0;
  const GuidanceResult first = planGuidance(b.grid, b.starts, b.goals, lacamOnly);
  expectValidSolution(b.grid, b.starts, b.goals, first);
  EXPECT_EQ(first.lnsIterationsRun, 0);

  const GuidanceResult improved = planGuidance(b.grid, b.starts, b.goals, GuidanceOptions{});
  expectValidSolution(b.grid, b.starts, b.goals, improved);
  EXPECT_EQ(improved.lacamNodes, first.lacamNodes);  // same LaCAM run underneath
  EXPECT_LE(improved.sumOfCosts, first.sumOfCosts);
  EXPECT_GT(improved.lnsIterationsRun, 0);

  const GuidanceResult again = planGuidance(b.grid, b.starts, b.goals, GuidanceOptions{});
  EXPECT_EQ(again.paths, improved.paths);
  EXPECT_EQ(again.sumOfCosts, improved.sumOfCosts);
  EXPECT_EQ(again.lnsIterationsRun, improved.lnsIterationsRun);
}

TEST(MapfGuidance, LnsNeverWorsensLacamAcrossSeeds) {
  const Benchmark b = loadBenchmark("room-32-32-4.map", "room-32-32-4-random-1.scen", 60);
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    GuidanceOptions options;
    options.seed = seed;
    options.lnsIterations = 200;
    GuidanceOptions lacamOnly = options;
    lacamOnly.lnsIterations = 0;
    const GuidanceResult base = planGuidance(b.grid, b.starts, b.goals, lacamOnly);
    const GuidanceResult lns = planGuidance(b.grid, b.starts, b.goals, options);
    expectValidSolution(b.grid, b.starts, b.goals, base);
    expectValidSolution(b.grid, b.starts, b.goals, lns);
    EXPECT_LE(lns.sumOfCosts, base.sumOfCosts) << "seed " << seed;
    EXPECT_LE(lns.lnsIterationsRun, 200);
  }
}

double pulledLength(const Grid& grid, const std::vector<Cell>& path) {
  const std::vector<Vec2> legs = stringPull(grid, path, 0.4);
  double length = 0.0;
  for (std::size_t k = 1; k < legs.size(); ++k) length += (legs[k] - legs[k - 1]).norm();
  return length;
}

// What the shapes are for: string-pulled guidance about as short as each agent's Theta* path.
// Without them LaCAM's and LNS's tie-breaks leave Ls around obstacles, and the pulled legs come
// out 10-15% longer on this map.
TEST(MapfGuidance, ShapedPathsPullIntoLegsNearlyAsShortAsThetaStar) {
  const Benchmark b = loadBenchmark("random-64-64-10.map", "random-64-64-10-random-5.scen", 50);
  double anyAngle = 0.0;
  for (std::size_t i = 0; i < b.starts.size(); ++i) {
    const auto path =
        thetaStarPath(b.grid, b.grid.centre(b.starts[i]), b.grid.centre(b.goals[i]), 0.4);
    ASSERT_TRUE(path.has_value());
    for (std::size_t k = 1; k < path->size(); ++k) anyAngle += ((*path)[k] - (*path)[k - 1]).norm();
  }
  const auto pulledTotal = [&](const GuidanceResult& r) {
    double total = 0.0;
    for (const auto& p : r.paths) total += pulledLength(b.grid, p);
    return total;
  };
  const GuidanceResult plain = planGuidance(b.grid, b.starts, b.goals, GuidanceOptions{});
  GuidanceOptions options;
  options.shapeRadius = 0.4;
  const GuidanceResult shaped = planGuidance(b.grid, b.starts, b.goals, options);
  expectValidSolution(b.grid, b.starts, b.goals, shaped);
  EXPECT_GT(pulledTotal(plain) / anyAngle, 1.08);
  EXPECT_LT(pulledTotal(shaped) / anyAngle, 1.03);
  EXPECT_LE(shaped.sumOfCosts, plain.sumOfCosts + 5);
}

}  // namespace
}  // namespace corca
