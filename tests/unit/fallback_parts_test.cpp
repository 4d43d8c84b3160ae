// Unit tests of the -MAPF fallback's parts (docs/fallback-protocol.md): plan progress, window and
// local goals, the one-to-one start assignment, and the bus's two delivery rules.
#include <gtest/gtest.h>

#include <random>

#include "common/engine/fallback_bus.h"
#include "common/fallback/fallback_window.h"
#include "common/fallback/plan_progress.h"
#include "common/fallback/start_assignment.h"
#include "tests/unit/test_grids.h"

namespace corca {
namespace {

TEST(PlanProgress, EnteringACellWaitsUntilItsEarlierVisitorHasMovedOn) {
  FallbackPlan plan;
  // Agent 1 leaves cell 11 for 12; agent 2 follows it from 10 into 11.
  plan.paths = {MemberPath{1, {11, 12}}, MemberPath{2, {10, 11}}};
  PlanProgress p(plan, 1);
  p.reach(0);
  EXPECT_FALSE(p.mayEnter(1));
  p.heard(1, 0);
  EXPECT_FALSE(p.mayEnter(1));
  EXPECT_TRUE(p.heard(1, 1));
  EXPECT_TRUE(p.mayEnter(1));
  EXPECT_FALSE(p.heard(1, 0));  // progress never goes back
  PlanProgress first(plan, 0);  // nobody was in 12 before agent 1
  first.reach(0);
  EXPECT_TRUE(first.mayEnter(1));
}

TEST(FallbackWindow, BoundingBoxPlusMarginClippedToTheMap) {
  const Grid g = test::openGrid(20, 10);
  const FallbackWindow w = windowAround(g, {{4, 2}, {8, 5}}, 3);
  EXPECT_EQ(w.lo, (Cell{1, 0}));
  EXPECT_EQ(w.hi, (Cell{11, 8}));
  const WindowGrid inst = windowGrid(g, w, {{5, 5}});
  EXPECT_EQ(inst.origin, (Cell{0, 0}));
  EXPECT_EQ(inst.grid.width(), 13);
  EXPECT_TRUE(inst.grid.blocked(inst.toLocal({5, 5})));
  EXPECT_FALSE(inst.grid.blocked(inst.toLocal({6, 5})));
}

TEST(FallbackWindow, LocalGoalIsWhereTheRouteLeavesTheWindowOrTheGoal) {
  const Grid g = test::openGrid(20, 10);
  const FallbackWindow w{{5, 2}, {9, 6}};
  EXPECT_EQ(routeExit(g, w, Vec2(6.5, 4.5), {Vec2(8.5, 4.5), Vec2(8.5, 9.5)}), (Cell{8, 7}));
  EXPECT_EQ(routeExit(g, w, Vec2(6.5, 4.5), {Vec2(7.5, 3.5)}), (Cell{7, 3}));
}

TEST(FallbackWindow, LocalGoalsAreDistinctFreeAndReachable) {
  // The right part of the window is cut off by a wall; a desired cell there is moved back.
  const Grid g = test::gridFromRows({
      "..........",
      "......@...",
      "......@...",
      "......@...",
      "..........",
  });
  const FallbackWindow w{{1, 1}, {8, 3}};
  WindowGrid inst = windowGrid(g, w, {{6, 0}, {6, 4}});
  const std::vector<Cell> starts = {inst.toLocal({2, 2}), inst.toLocal({3, 2}),
                                    inst.toLocal({4, 2})};
  const auto goals = distinctGoals(inst, {{5, 2}, {5, 2}, {8, 2}}, starts, {0, 1, 2});
  ASSERT_TRUE(goals);
  EXPECT_EQ((*goals)[0], (Cell{5, 2}));
  EXPECT_NE((*goals)[1], (*goals)[0]);
  EXPECT_NE((*goals)[2], (*goals)[0]);
  EXPECT_NE((*goals)[2], (*goals)[1]);
  for (const Cell& c : *goals) EXPECT_LT(c.x, 6);  // the cut-off side is out of reach
}

TEST(StartAssignment, HungarianFindsTheCheapestAssignment) {
  // Greedy row by row would take column 0 for row 0 (cost 1) and pay 10 for row 1.
  const std::vector<double> cost = {1, 2,  3,  //
                                    1, 10, 10};
  EXPECT_EQ(minCostAssignment(cost, 2, 3), (std::vector<int>{1, 0}));
}

bool segmentsCross(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  const auto side = [](Vec2 p, Vec2 q, Vec2 r) {
    return (q.x() - p.x()) * (r.y() - p.y()) - (q.y() - p.y()) * (r.x() - p.x());
  };
  return side(a, b, c) * side(a, b, d) < 0 && side(c, d, a) * side(c, d, b) < 0;
}

TEST(StartAssignment, OneToOneWithoutLegsThatCross) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> coord(2.0, 6.0);
  const Grid g = test::openGrid(8, 8);
  for (int trial = 0; trial < 30; ++trial) {
    std::vector<Vec2> pos;
    while (pos.size() < 8) {
      const Vec2 p(coord(rng), coord(rng));
      bool apart = true;
      for (const Vec2& q : pos) apart = apart && (p - q).norm() >= 0.8;
      if (apart) pos.push_back(p);
    }
    const auto cells = assignStartCells(g, pos);
    ASSERT_TRUE(cells) << trial;
    for (std::size_t i = 0; i < pos.size(); ++i) {
      EXPECT_LE(std::abs((*cells)[i].x - g.cellAt(pos[i]).x), 1);
      for (std::size_t j = i + 1; j < pos.size(); ++j) {
        EXPECT_NE((*cells)[i], (*cells)[j]);
        EXPECT_FALSE(segmentsCross(pos[i], g.centre((*cells)[i]), pos[j], g.centre((*cells)[j])))
            << "trial " << trial << " members " << i << " and " << j;
      }
    }
  }
}

TEST(StartAssignment, NoAssignmentWhenThereAreTooFewCells) {
  const Grid g = test::gridFromRows({"@@@", "@.@", "@@@"});
  EXPECT_FALSE(assignStartCells(g, {Vec2(1.4, 1.5), Vec2(1.6, 1.5)}));
}

TEST(FallbackBus, RequestsByRangeFromTheSendersPublishedPositionOthersByAddress) {
  FallbackBus bus(3.0);
  FallbackOutbox a, b;
  a.requests.push_back(FallbackRequest{4, FallbackGroupKey{4, 0}, 0});
  a.plans.push_back(FallbackPlan{});
  a.plans[0].sender = 4;
  a.plans[0].recipients = {1, 9, 9};
  b.joins.push_back(FallbackJoin{});
  b.joins[0].sender = 2;
  b.joins[0].recipients = {9};
  b.joins[0].position = Vec2(1, 0);
  b.joins.push_back(b.joins[0]);
  b.joins[1].position = Vec2(2, 0);
  FallbackOutbox c;
  c.joins.push_back(FallbackJoin{});
  c.joins[0].sender = 1;
  c.joins[0].recipients = {9};
  bus.publish(a);
  bus.publish(b);
  bus.publish(c);
  std::vector<AgentState> states(3);
  states[0].id = 4;
  states[0].position = Vec2(10, 10);
  bus.advance(states);
  FallbackInbox in;
  bus.deliver(1, Vec2(12.9, 10), in);  // 2.9 m from the sender: in range
  EXPECT_EQ(in.requests.size(), 1u);
  EXPECT_EQ(in.plans.size(), 1u);
  bus.deliver(9, Vec2(13.0, 10), in);  // exactly 3 m: out of range (strict), addressed still
  EXPECT_TRUE(in.requests.empty());
  ASSERT_EQ(in.plans.size(), 1u);  // listed twice, delivered once
  ASSERT_EQ(in.joins.size(), 3u);  // by sender id, then message order
  EXPECT_EQ(in.joins[0]->sender, 1);
  EXPECT_EQ(in.joins[1]->position.x(), 1.0);
  EXPECT_EQ(in.joins[2]->position.x(), 2.0);
  bus.deliver(4, Vec2(10, 10), in);  // the sender itself hears nothing
  EXPECT_TRUE(in.requests.empty());
  bus.advance({});  // delivered once only
  bus.deliver(9, Vec2(13.0, 10), in);
  EXPECT_TRUE(in.joins.empty());
}

}  // namespace
}  // namespace corca
