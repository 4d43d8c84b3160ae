// Agents whose starts lie inside one corridor, heading opposite ways (issue 22, "The invariant is
// already broken once"; docs/corridor-tokens.md, "Starting inside"): the plan keeps the planner's
// way out for the one it backs out, or makes one of them start behind the other, and the run's
// conflict counter sees a breach present from the first step.
#include <gtest/gtest.h>

#include "common/engine/simulation.h"
#include "io/plan_io.h"
#include "tests/unit/test_grids.h"

namespace corca {
namespace {

struct StartInside {
  explicit StartInside(std::vector<AgentTask> t) : tasks(std::move(t)) {
    Params params = test::corcaParams();
    params.maxSteps = 3000;
    world = std::make_shared<const StaticWorld>(grid, params);
    plan = preprocess(*world, tasks);
  }
  // Runs to the end; the corridor conflicts counted.
  std::int64_t run(StopReason& stop) const {
    Simulation sim(world, tasks, plan);
    while (!sim.finished()) sim.step();
    stop = sim.monitor().stopReason();
    EXPECT_EQ(sim.monitor().agentCollisions(), 0);
    return sim.monitor().corridorConflicts();
  }

  Grid grid = test::twoRooms();  // one corridor, cells (6, 3) to (12, 3)
  std::vector<AgentTask> tasks;
  std::shared_ptr<const StaticWorld> world;
  FleetPlan plan;
};

TEST(CorridorStartInside, FaceToFaceTheOneThePlannerBacksOutKeepsItsWayOut) {
  const Grid grid = test::twoRooms();
  // 0 heads east, 1 west, face to face: the planner takes one of them out through the other's end
  // and back. Cut as a loop, that way out left both facing each other from the start.
  StartInside s({{grid.centre({8, 3}), grid.centre({15, 3}), 2},
                 {grid.centre({10, 3}), grid.centre({3, 3}), 3}});
  ASSERT_TRUE(s.plan.guidance.solved);
  const auto& first0 = s.plan.agents[0].traversals.front();
  const auto& first1 = s.plan.agents[1].traversals.front();
  EXPECT_FALSE(first0.entersFromOutside);
  EXPECT_FALSE(first1.entersFromOutside);
  // The one backed out leaves ahead of the other, the same way, and comes back through.
  EXPECT_EQ(first0.direction, first1.direction);
  const std::size_t backedOut = first0.direction == 0 ? 1 : 0;
  const std::vector<Traversal>& way = s.plan.agents[backedOut].traversals;
  ASSERT_EQ(way.size(), 2u);
  EXPECT_TRUE(way[1].entersFromOutside);
  EXPECT_NE(way[1].direction, way[0].direction);
  EXPECT_FALSE(s.plan.agents[0].startsBehind);
  EXPECT_FALSE(s.plan.agents[1].startsBehind);
  StopReason stop{};
  EXPECT_EQ(s.run(stop), 0);
  EXPECT_EQ(stop, StopReason::kSolved);
}

TEST(CorridorStartInside, MovingApartTheOneLeavingLaterStartsBehind) {
  const Grid grid = test::twoRooms();
  // 0 leaves west after one cell, 1 east after three: both inside from the start, opposite ways.
  StartInside s({{grid.centre({7, 3}), grid.centre({3, 3}), 2},
                 {grid.centre({10, 3}), grid.centre({15, 3}), 3}});
  EXPECT_NE(s.plan.agents[0].traversals.front().direction,
            s.plan.agents[1].traversals.front().direction);
  EXPECT_FALSE(s.plan.agents[0].startsBehind);
  EXPECT_TRUE(s.plan.agents[1].startsBehind);
  StopReason stop{};
  EXPECT_EQ(s.run(stop), 0);
  EXPECT_EQ(stop, StopReason::kSolved);
  // Without the plan's order both hold the corridor from the first step, and the counter sees it.
  s.plan.agents[1].startsBehind = false;
  EXPECT_GT(s.run(stop), 0);
}

TEST(CorridorStartInside, APlanReadFromItsFileStartsTheSameAgentsBehind) {
  const Grid grid = test::twoRooms();
  StartInside s({{grid.centre({7, 3}), grid.centre({3, 3}), 2},
                 {grid.centre({10, 3}), grid.centre({15, 3}), 3}});
  const proto::PlanFile file =
      io::toPlanFile(s.plan, s.world->params, grid, s.tasks, "two-rooms", "two-rooms.scen");
  const FleetPlan read = io::fromPlanFile(file, "two-rooms.plan", grid, s.tasks, "two-rooms");
  ASSERT_EQ(read.agents.size(), 2u);
  EXPECT_FALSE(read.agents[0].startsBehind);
  EXPECT_TRUE(read.agents[1].startsBehind);
}

TEST(CorridorStartInside, TheCounterSeesBothDirectionsInsideOncePerCorridorAndStep) {
  const Grid grid = test::twoRooms();
  RunMonitor monitor(grid, test::corcaParams(), {grid.centre({3, 3}), grid.centre({15, 3})});
  const auto inside = [](int agent, int corridor, int direction) {
    return CorridorToken{agent, corridor, static_cast<std::int8_t>(direction), -1,
                         TokenStatus::kEntered};
  };
  monitor.observeTokens({inside(0, 2, 0), inside(1, 2, 0), inside(2, 5, 1)});
  EXPECT_EQ(monitor.corridorConflicts(), 0);
  CorridorToken granted = inside(3, 2, 1);
  granted.status = TokenStatus::kGranted;  // not inside yet
  monitor.observeTokens({inside(0, 2, 0), granted});
  EXPECT_EQ(monitor.corridorConflicts(), 0);
  monitor.observeTokens(
      {inside(0, 2, 0), inside(1, 2, 1), inside(4, 2, 1), inside(2, 5, 1), inside(5, 5, 0)});
  EXPECT_EQ(monitor.corridorConflicts(), 2);
}

}  // namespace
}  // namespace corca
