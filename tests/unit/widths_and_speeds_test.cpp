// Robots of different sizes and speeds in one fleet (issue 21 item 3): the bodies' rules, ORCA
// and the referee at the sum of the true radii, a mixed crossing solved in-process, and a plan
// that carries the bodies through a file.
#include <gtest/gtest.h>

#include "common/engine/run_monitor.h"
#include "common/engine/simulation.h"
#include "common/map/input_error.h"
#include "common/map/validate.h"
#include "common/plan/agent_body.h"
#include "io/plan_io.h"
#include "tests/unit/test_grids.h"

namespace corca {
namespace {

Grid crossingGrid() {
  return test::gridFromRows(std::vector<std::string>(9, std::string(15, '.')));
}

AgentTask task(Vec2 start, Vec2 goal, int line, double radius, double maxSpeed) {
  AgentTask t{start, goal, line};
  t.radius = radius;
  t.maxSpeed = maxSpeed;
  return t;
}

// A crossing: a large slow robot and a small fast one swap ends head-on, and two more cross them.
std::vector<AgentTask> mixedCrossing() {
  return {task(Vec2(1.5, 4.5), Vec2(13.5, 4.5), 1, 0.35, 0.5),
          task(Vec2(13.5, 4.5), Vec2(1.5, 4.5), 2, 0.2, 1.0),
          task(Vec2(7.5, 0.5), Vec2(7.5, 8.5), 3, 0.2, 1.0),
          task(Vec2(7.5, 8.5), Vec2(7.5, 0.5), 4, 0.35, 0.5)};
}

TEST(AgentBody, ScenarioValuesOverrideTheParameters) {
  const Params params;
  AgentTask plain{Vec2(1, 1), Vec2(2, 2), 1};
  EXPECT_EQ(bodyOf(plain, params).radius, params.radius);
  EXPECT_EQ(bodyOf(plain, params).maxSpeed, params.maxSpeed);
  const AgentTask big = task(Vec2(1, 1), Vec2(2, 2), 1, 0.35, 0.5);
  EXPECT_EQ(bodyOf(big, params).radius, 0.35);
  EXPECT_EQ(bodyOf(big, params).maxSpeed, 0.5);
  EXPECT_TRUE(uniformBodies(bodiesOf({plain, plain}, params), params));
  EXPECT_FALSE(uniformBodies(bodiesOf({plain, big}, params), params));
  EXPECT_EQ(fastestSpeed(bodiesOf({big}, params), params), params.maxSpeed);
}

TEST(AgentBody, RefusesBodiesThatCloseOneCellPassages) {
  const Params params;  // margin 0.1, cells of 1 m
  EXPECT_FALSE(checkBody(AgentBody{0.39, 1.0}, params));
  const auto half = checkBody(AgentBody{0.4, 1.0}, params);
  ASSERT_TRUE(half);
  EXPECT_NE(half->find("half a cell"), std::string::npos) << *half;
  // A differential base's tracking error counts too.
  EXPECT_FALSE(checkBody(AgentBody{0.36, 1.0}, params, 0.0));
  EXPECT_TRUE(checkBody(AgentBody{0.36, 1.0}, params, 0.05));
  EXPECT_TRUE(checkBody(AgentBody{0.0, 1.0}, params));
  EXPECT_TRUE(checkBody(AgentBody{std::nan(""), 1.0}, params));
  EXPECT_TRUE(checkBody(AgentBody{0.3, -1.0}, params));
  EXPECT_TRUE(checkBody(AgentBody{0.3, std::numeric_limits<double>::infinity()}, params));
}

TEST(AgentBody, OrcaKeepsALargeAndASmallRobotApartAtTheSumOfRadii) {
  const Grid grid = crossingGrid();
  Params params;
  auto world = std::make_shared<const StaticWorld>(grid, params);
  const std::vector<AgentTask> tasks = {task(Vec2(1.5, 4.5), Vec2(13.5, 4.5), 1, 0.38, 1.0),
                                        task(Vec2(13.5, 4.5), Vec2(1.5, 4.5), 2, 0.2, 1.0)};
  Simulation sim(world, tasks, preprocess(*world, tasks));
  double closest = 1e9;
  while (!sim.finished()) {
    sim.step();
    closest = std::min(closest, (sim.positions()[0] - sim.positions()[1]).norm());
  }
  EXPECT_EQ(sim.monitor().stopReason(), StopReason::kSolved);
  // Apart by more than twice the small one's radius plus margin: the large one's size counts.
  // They pass at the sum of their radii plus both margins, 0.78 m: not at twice the small one's
  // (0.6 m), nor at twice the run's radius (0.8 m).
  const double keep = 0.38 + 0.2 + 2.0 * params.safetyMargin;
  EXPECT_GE(closest, 0.38 + 0.2);
  EXPECT_NEAR(closest, keep, 0.01);
  EXPECT_LT(closest, 2.0 * params.velocityRadius() - 0.01);
}

TEST(AgentBody, MixedCrossingIsSolvedWithoutContactAtTheTrueRadii) {
  const Grid grid = crossingGrid();
  for (const Algorithm algo : {Algorithm::kOrca, Algorithm::kCorca}) {
    Params params;
    params.algorithm = algo;
    auto world = std::make_shared<const StaticWorld>(grid, params);
    const std::vector<AgentTask> tasks = mixedCrossing();
    const FleetPlan plan = preprocess(*world, tasks);
    Simulation sim(world, tasks, plan);
    std::vector<double> fastest(tasks.size(), 0.0);
    double worst = 1e9;  // the least distance between centres less the sum of the radii
    while (!sim.finished()) {
      sim.step();
      const auto& p = sim.positions();
      for (std::size_t i = 0; i < p.size(); ++i) {
        fastest[i] = std::max(fastest[i], sim.velocities()[i].norm());
        for (std::size_t j = i + 1; j < p.size(); ++j)
          worst = std::min(worst, (p[i] - p[j]).norm() - *tasks[i].radius - *tasks[j].radius);
      }
    }
    EXPECT_EQ(sim.monitor().stopReason(), StopReason::kSolved) << algorithmName(algo);
    EXPECT_EQ(sim.monitor().agentCollisions(), 0);
    EXPECT_EQ(sim.monitor().obstacleCollisions(), 0);
    EXPECT_GE(worst, 0.0) << algorithmName(algo);
    for (std::size_t i = 0; i < tasks.size(); ++i)
      EXPECT_LE(fastest[i], *tasks[i].maxSpeed + 1e-9) << "agent " << i;
  }
}

TEST(AgentBody, RefereeJudgesContactsAtTheSumOfTrueRadii) {
  const Grid grid = crossingGrid();
  const Params params;
  const std::vector<Vec2> goals = {Vec2(1.5, 1.5), Vec2(5.5, 5.5)};
  const std::vector<Vec2> still(2, Vec2::Zero());
  // 0.5 m apart: a contact at the default radius (sum 0.6), none for radii 0.2 and 0.25 (sum
  // 0.45), one for 0.2 and 0.35 (sum 0.55).
  const std::vector<Vec2> at = {Vec2(4.0, 4.5), Vec2(4.5, 4.5)};
  RunMonitor uniform(grid, params, goals);
  uniform.observe(1, at, still);
  EXPECT_EQ(uniform.agentCollisions(), 1);
  RunMonitor small(grid, params, goals);
  small.useRadii({0.2, 0.25});
  small.observe(1, at, still);
  EXPECT_EQ(small.agentCollisions(), 0);
  RunMonitor mixed(grid, params, goals);
  mixed.useRadii({0.2, 0.35});
  mixed.observe(1, at, still);
  EXPECT_EQ(mixed.agentCollisions(), 1);
  // A wall at each robot's own radius: 0.3 m from the map's edge touches a 0.35 robot only.
  const std::vector<Vec2> byWall = {Vec2(0.3, 2.5), Vec2(5.5, 5.5)};
  RunMonitor wall(grid, params, goals);
  wall.useRadii({0.2, 0.2});
  wall.observe(1, byWall, still);
  EXPECT_EQ(wall.obstacleCollisions(), 0);
  RunMonitor wallBig(grid, params, goals);
  wallBig.useRadii({0.35, 0.2});
  wallBig.observe(1, byWall, still);
  EXPECT_EQ(wallBig.obstacleCollisions(), 1);
}

TEST(AgentBody, StartsKeepTheSumOfTheirRadiiApart) {
  const Grid grid = crossingGrid();
  Scenario s;
  s.source = "x.scenario";
  s.mapWidth = grid.width();
  s.mapHeight = grid.height();
  s.agents = {task(Vec2(4.0, 4.5), Vec2(1.5, 1.5), 1, 0.2, 1.0),
              task(Vec2(4.5, 4.5), Vec2(5.5, 5.5), 2, 0.25, 1.0)};
  EXPECT_NO_THROW(validateInstance(grid, s, 0.3, ""));  // 0.5 apart, radii sum 0.45
  s.agents[1].radius = 0.35;
  try {
    validateInstance(grid, s, 0.3, "");
    FAIL() << "starts closer than the sum of their radii were accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("x.scenario:2: "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("sum of their radii = 0.55"), std::string::npos)
        << e.what();
  }
}

TEST(AgentBody, PlanFileCarriesTheBodies) {
  const Grid grid = crossingGrid();
  Params params;
  params.algorithm = Algorithm::kCorca;
  const StaticWorld world(grid, params);
  const std::vector<AgentTask> tasks = mixedCrossing();
  const FleetPlan plan = preprocess(world, tasks);
  const proto::PlanFile file = io::toPlanFile(plan, params, grid, tasks, "open.map", "x.scenario");
  EXPECT_TRUE(file.agents(0).has_radius());
  const FleetPlan back = io::fromPlanFile(file, "x.plan", grid, tasks, "open.map");
  ASSERT_EQ(back.bodies.size(), tasks.size());
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    EXPECT_EQ(back.bodies[i].radius, *tasks[i].radius);
    EXPECT_EQ(back.bodies[i].maxSpeed, *tasks[i].maxSpeed);
  }
  // A fleet of one kind writes no bodies: its plan files stay as they were.
  std::vector<AgentTask> plain = tasks;
  for (AgentTask& t : plain) t.radius = t.maxSpeed = std::nullopt;
  const proto::PlanFile uniform =
      io::toPlanFile(preprocess(world, plain), params, grid, plain, "open.map", "x.scenario");
  EXPECT_FALSE(uniform.agents(0).has_radius());
  EXPECT_FALSE(uniform.agents(0).has_max_speed());
  // The plan is authoritative: a scenario that says otherwise is refused, naming the agent.
  std::vector<AgentTask> other = tasks;
  other[2].radius = 0.25;
  try {
    io::fromPlanFile(file, "x.plan", grid, other, "open.map");
    FAIL() << "a scenario disagreeing with the plan was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("agent 2"), std::string::npos) << e.what();
  }
  // So is a plan whose body closes one-cell passages.
  proto::PlanFile bad = file;
  bad.mutable_agents(1)->set_radius(0.45);
  std::vector<AgentTask> asked = tasks;
  asked[1].radius = 0.45;
  EXPECT_THROW(io::fromPlanFile(bad, "x.plan", grid, asked, "open.map"), InputError);
}

}  // namespace
}  // namespace corca
