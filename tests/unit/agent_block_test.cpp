#include "common/engine/agent_block.h"

#include <gtest/gtest.h>

#include "common/plan/fleet_plan.h"
#include "tests/unit/test_grids.h"

namespace corca {
namespace {

// An S-shaped route: right along the bottom, up at the right, left along the middle, up at the
// left, right along the top. On the middle leg the route's first waypoints lie behind, to the
// right: a resumed agent that aimed at them again would turn back.
Grid sBend() {
  return test::gridFromRows({
      "............",
      "............",
      "@@@@@@@@@...",
      "............",
      "............",
      "...@@@@@@@@@",
      "............",
      "............",
  });
}

struct Fleet {
  std::shared_ptr<const StaticWorld> world;
  std::vector<AgentTask> tasks;
  FleetPlan plan;
};

Fleet sBendFleet(Algorithm algorithm) {
  Params params;
  params.algorithm = algorithm;
  Fleet f;
  f.world = std::make_shared<const StaticWorld>(sBend(), params);
  f.tasks = {{Vec2(1.5, 1.0), Vec2(10.5, 7.0), 1}};
  f.plan = preprocess(*f.world, f.tasks);
  return f;
}

// Steps the block alone until its agent is within the goal tolerance or `limit` steps pass; returns
// the steps taken.
std::int64_t stepUntilParked(AgentBlock& block, const StaticWorld& world, std::int64_t from,
                             std::int64_t limit, double& minGoalDistance) {
  LocalBus bus = busFor(world);
  const Vec2 goal = block.agents()[0].goal();
  for (std::int64_t step = from; step < from + limit; ++step) {
    block.publishTo(bus, step);
    bus.advance();
    block.step(step, bus);
    minGoalDistance = std::min(minGoalDistance, (block.positions()[0] - goal).norm());
    if ((block.positions()[0] - goal).norm() < world.params.goalTolerance) return step + 1 - from;
  }
  return limit;
}

class Resume : public ::testing::TestWithParam<Algorithm> {};

TEST_P(Resume, ContinuesFromWhereTheFleetLastSawItNotFromTheStart) {
  const Fleet f = sBendFleet(GetParam());
  AgentBlock original(f.world, f.tasks, f.plan, 0, 1);
  LocalBus bus = busFor(*f.world);
  std::int64_t step = 0;
  // Run until it is well into the middle leg, heading left.
  const auto onMiddleLeg = [](const Vec2& p) { return p.y() > 3.0 && p.y() < 5.0 && p.x() < 7.0; };
  for (; step < 400 && !onMiddleLeg(original.positions()[0]); ++step) {
    original.publishTo(bus, step);
    bus.advance();
    original.step(step, bus);
  }
  const Vec2 there = original.positions()[0];
  ASSERT_TRUE(onMiddleLeg(there)) << "never reached the middle leg: " << there.transpose();

  AgentBlock restarted(f.world, f.tasks, f.plan, 0, 1);
  restarted.resume({there});
  EXPECT_EQ(restarted.positions()[0], there);
  EXPECT_EQ(restarted.velocities()[0], Vec2::Zero());
  const std::vector<AgentState> states = restarted.states(step);
  EXPECT_EQ(states[0].position, there);
  EXPECT_EQ(states[0].velocity, Vec2::Zero());

  // On, not back: the start and the first bend are to the right.
  LocalBus restartedBus = busFor(*f.world);
  double rightmost = there.x();
  for (const std::int64_t resumed = step; step < resumed + 20; ++step) {
    restarted.publishTo(restartedBus, step);
    restartedBus.advance();
    restarted.step(step, restartedBus);
    rightmost = std::max(rightmost, restarted.positions()[0].x());
  }
  EXPECT_LT(rightmost, there.x() + 0.2);

  double closest = 1e9;
  const std::int64_t steps = stepUntilParked(restarted, *f.world, step, 600, closest);
  EXPECT_LT(steps, 600) << "the resumed agent never reached its goal; closest " << closest;
}

INSTANTIATE_TEST_SUITE_P(Algorithms, Resume, ::testing::Values(Algorithm::kOrca, Algorithm::kCorca),
                         [](const auto& info) { return std::string(algorithmName(info.param)); });

TEST(Resume, NeedsAPositionForEveryHostedAgent) {
  const Fleet f = sBendFleet(Algorithm::kCorca);
  AgentBlock block(f.world, f.tasks, f.plan, 0, 1);
  EXPECT_THROW(block.resume({}), std::invalid_argument);
}

}  // namespace
}  // namespace corca

namespace corca {
namespace {

// One single-cell corridor at (4, 2) between two open halves.
Fleet oneDoor() {
  Params params;
  params.algorithm = Algorithm::kCorca;
  Fleet f;
  f.world = std::make_shared<const StaticWorld>(test::gridFromRows({
                                                    "..........",
                                                    "..........",
                                                    "@@@@.@@@@@",
                                                    "..........",
                                                    "..........",
                                                }),
                                                params);
  f.tasks = {{Vec2(1.5, 0.5), Vec2(8.5, 4.5), 1}};
  f.plan = preprocess(*f.world, f.tasks);
  return f;
}

std::optional<CorridorToken> tokenAfterOneStep(AgentBlock& block, const StaticWorld& world) {
  LocalBus bus = busFor(world);
  block.publishTo(bus, 100);
  bus.advance();
  block.step(100, bus);
  return block.lastDecisions()[0].token;
}

TEST(ResumeCorridors, ACorridorBehindIsDone) {
  const Fleet f = oneDoor();
  const int door = f.world->corridors.corridorAt(Cell{4, 2});
  ASSERT_GE(door, 0);
  AgentBlock fresh(f.world, f.tasks, f.plan, 0, 1);
  EXPECT_EQ(fresh.agents()[0].corridorOfInterest(), door);
  AgentBlock resumed(f.world, f.tasks, f.plan, 0, 1);
  resumed.resume({Vec2(6.5, 3.5)});
  EXPECT_EQ(resumed.agents()[0].corridorOfInterest(), -1);
  EXPECT_FALSE(tokenAfterOneStep(resumed, *f.world));
}

TEST(ResumeCorridors, ACorridorItStandsInIsHeldAheadOfEveryClaim) {
  const Fleet f = oneDoor();
  AgentBlock resumed(f.world, f.tasks, f.plan, 0, 1);
  resumed.resume({Vec2(4.5, 2.5)});
  const auto token = tokenAfterOneStep(resumed, *f.world);
  ASSERT_TRUE(token);
  EXPECT_EQ(token->corridor, f.world->corridors.corridorAt(Cell{4, 2}));
  EXPECT_EQ(token->status, TokenStatus::kEntered);
  EXPECT_EQ(token->claimStep, -1);
}

TEST(ResumeCorridors, ACorridorAheadIsStillClaimed) {
  const Fleet f = oneDoor();
  AgentBlock resumed(f.world, f.tasks, f.plan, 0, 1);
  resumed.resume({Vec2(3.5, 1.5)});  // 1.4 m from the door: approaching
  const auto token = tokenAfterOneStep(resumed, *f.world);
  ASSERT_TRUE(token);
  EXPECT_EQ(token->status, TokenStatus::kClaim);
  EXPECT_EQ(token->claimStep, 100);
}

}  // namespace
}  // namespace corca
