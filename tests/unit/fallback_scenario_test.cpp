// Scenario tests of the -MAPF fallback (docs/fallback-protocol.md): a one-cell gap with agents
// pressing from both sides, where plain ORCA* stalls and ORCA*-MAPF gets everyone through.
#include <gtest/gtest.h>

#include <cstdlib>
#include <iostream>

#include "common/engine/simulation.h"
#include "tests/unit/test_grids.h"

namespace corca {
namespace {

// A wall down the middle of a 13 x 9 room with one free cell in it.
Grid gapRoom() {
  return test::gridFromRows({
      "@@@@@@@@@@@@@",
      "@.....@.....@",
      "@.....@.....@",
      "@.....@.....@",
      "@...........@",
      "@.....@.....@",
      "@.....@.....@",
      "@.....@.....@",
      "@@@@@@@@@@@@@",
  });
}

// Three agents on each side, each heading for the mirror cell on the other side.
std::vector<AgentTask> pressingFromBothSides(const Grid& g) {
  std::vector<AgentTask> tasks;
  const Cell left[] = {{5, 4}, {4, 3}, {4, 5}};
  for (const Cell& c : left) tasks.push_back({g.centre(c), g.centre({12 - c.x, c.y}), 0});
  for (const Cell& c : left) tasks.push_back({g.centre({12 - c.x, c.y}), g.centre(c), 0});
  return tasks;
}

// Checks that each solve is made by the initiator of its group, and counts them.
struct LeaderCheck : SolveObserver {
  const Simulation* sim = nullptr;
  int solves = 0;
  int byNonLeader = 0;
  void solveStarted(std::size_t agent) override {
    ++solves;
    const FallbackController* f = sim->agents()[agent].fallback();
    if (!f || f->group() != static_cast<std::int32_t>(agent)) ++byNonLeader;
  }
  void solveFinished(std::size_t) override {}
};

struct Outcome {
  StopReason stop = StopReason::kRunning;
  FallbackStats stats;
  std::int64_t steps = 0;
  std::vector<Vec2> positions;
  int observedSolves = 0;
  int solvesByNonLeaders = 0;
};

Outcome run(Algorithm algo, std::int64_t maxSteps = 6000) {
  const Grid grid = gapRoom();
  const std::vector<AgentTask> tasks = pressingFromBothSides(grid);
  Params params;
  params.algorithm = algo;
  params.maxSteps = maxSteps;
  auto world = std::make_shared<const StaticWorld>(grid, params);
  Simulation sim(world, tasks, preprocess(*world, tasks));
  LeaderCheck leaders;
  leaders.sim = &sim;
  sim.setSolveObserver(&leaders);
  const bool verbose = std::getenv("CORCA_TEST_VERBOSE") != nullptr;
  while (!sim.finished()) {
    sim.step();
    if (verbose && sim.steps() % 10 == 0) {
      std::cout << sim.steps();
      for (std::size_t i = 0; i < sim.agentCount(); ++i) {
        const Decision& d = sim.lastDecisions()[i];
        std::cout << " | " << i << " (" << sim.positions()[i].x() << "," << sim.positions()[i].y()
                  << ") m" << int(d.mode) << " p" << int(d.fallbackPhase) << " g" << d.fallbackGroup
                  << " w(" << d.waypoint.x() << "," << d.waypoint.y() << ")";
      }
      std::cout << "\n";
    }
  }
  return Outcome{
      sim.monitor().stopReason(), sim.fallbackStats(), sim.steps(), sim.positions(), leaders.solves,
      leaders.byNonLeader};
}

TEST(FallbackScenario, PlainOrcaStallsAtAGapPressedFromBothSides) {
  EXPECT_NE(run(Algorithm::kOrca).stop, StopReason::kSolved);
}

TEST(FallbackScenario, OrcaMapfGetsEveryoneThroughTheGap) {
  const Outcome o = run(Algorithm::kOrcaMapf);
  EXPECT_EQ(o.stop, StopReason::kSolved);
  EXPECT_GE(o.stats.calls, 1);
  // One solve per group, by its leader; the engine saw each one (that is what tools time).
  EXPECT_EQ(o.observedSolves, o.stats.calls);
  EXPECT_EQ(o.solvesByNonLeaders, 0);
  EXPECT_GE(o.stats.agents, 2 * o.stats.calls);
}

TEST(FallbackScenario, CorcaMapfGetsEveryoneThroughTheGapToo) {
  EXPECT_EQ(run(Algorithm::kCorcaMapf).stop, StopReason::kSolved);
}

TEST(FallbackScenario, SameInputGivesBitIdenticalRuns) {
  const Outcome a = run(Algorithm::kOrcaMapf);
  const Outcome b = run(Algorithm::kOrcaMapf);
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(a.stats.calls, b.stats.calls);
  ASSERT_EQ(a.positions.size(), b.positions.size());
  for (std::size_t i = 0; i < a.positions.size(); ++i) {
    EXPECT_EQ(a.positions[i].x(), b.positions[i].x());
    EXPECT_EQ(a.positions[i].y(), b.positions[i].y());
  }
}

}  // namespace
}  // namespace corca
