// Unit tests of one agent's side of the -MAPF fallback (docs/fallback-protocol.md): trigger
// conditions (parked agents excluded), group formation and meeting requests, the single leader's
// solve, timeouts and re-trigger.
#include "common/fallback/fallback_controller.h"

#include <gtest/gtest.h>

#include "tests/unit/test_grids.h"

namespace corca {
namespace {

// Drives one controller by hand: its own state, the states it sees and its inbox.
struct Driver {
  StaticWorld world;
  FallbackController controller;
  std::vector<Vec2> route;
  std::vector<AgentState> neighbours;
  std::vector<const AgentState*> seen;
  FallbackSituation self;
  explicit Driver(int window = 5)
      : world(test::openGrid(12, 12),
              [&] {
                Params p;
                p.mapfStallWindow = window;
                return p;
              }()),
        controller(window) {
    self.id = 5;
    self.position = Vec2(5.5, 5.5);
    self.goal = Vec2(10.5, 5.5);
    route = {Vec2(10.5, 5.5)};
  }
  FallbackCommand step(std::int64_t k, const FallbackInbox& inbox, FallbackOutbox& out) {
    seen.clear();
    for (const AgentState& s : neighbours) seen.push_back(&s);
    self.step = k;
    self.route = &route;
    self.seen = &seen;
    return controller.update(world, self, inbox, out);
  }
  // Steps with an empty inbox until the window is full; returns the last outbox.
  FallbackOutbox stallFor(int steps, std::int64_t from = 0) {
    FallbackOutbox out;
    for (int k = 0; k < steps; ++k) {
      out = FallbackOutbox{};
      step(from + k, FallbackInbox{}, out);
    }
    return out;
  }
};

AgentState stalledNeighbour(std::int32_t id, Vec2 at) {
  AgentState s;
  s.id = id;
  s.position = at;
  s.stalled = true;
  return s;
}

TEST(StallMeter, StalledOnlyOnceAFullWindowIsSlowAndAgainAfterReset) {
  StallMeter m(3);
  m.add(0.0);
  m.add(0.0);
  EXPECT_FALSE(m.stalled(0.1));
  m.add(0.0);
  EXPECT_TRUE(m.stalled(0.1));
  m.add(1.0);  // mean 1/3 over the last three
  EXPECT_FALSE(m.stalled(0.1));
  m.reset();
  m.add(0.0);
  EXPECT_FALSE(m.stalled(0.1));
}

// Two agents face to face in a one-cell aisle push each other back and forth as a pair, fast
// enough to pass the speed test for ever; no progress towards the goal counts too.
TEST(StallMeter, MovingWithoutGettingNearerTheGoalCountsAsStalled) {
  StallMeter pushedAbout(3, 5);
  StallMeter onItsWay(3, 5);
  for (int k = 0; k < 6; ++k) {
    pushedAbout.add(0.8);
    pushedAbout.addDistance(k % 2 == 0 ? 10.0 : 12.0);
    onItsWay.add(0.8);
    onItsWay.addDistance(10.0 - 0.6 * k);
  }
  EXPECT_TRUE(pushedAbout.stalled(0.1));
  EXPECT_FALSE(onItsWay.stalled(0.1));
  pushedAbout.restartProgress();  // waiting for a corridor: the count starts afresh
  EXPECT_FALSE(pushedAbout.stalled(0.1));
}

TEST(FallbackTrigger, StalledAgentNextToAStalledNeighbourSendsARequest) {
  Driver d;
  d.neighbours = {stalledNeighbour(7, Vec2(6.5, 5.5))};
  const FallbackOutbox out = d.stallFor(5);
  ASSERT_EQ(out.requests.size(), 1u);
  EXPECT_EQ(out.requests[0].group, (FallbackGroupKey{5, 4}));
  EXPECT_EQ(out.requests[0].hop, 0);
  EXPECT_EQ(d.controller.phase(), FallbackPhase::kCollecting);
}

// Next to an agent waiting for a corridor the crowd is queueing and starts no group, unless the
// stalled agent is the one granted the corridor, whom the queue waits for: then it is deadlocked.
TEST(FallbackTrigger, NextToAQueueOnlyTheGrantedAgentStartsOne) {
  AgentState waiter = stalledNeighbour(7, Vec2(6.5, 5.5));
  waiter.mode = AgentMode::kDrift;
  Driver queued;
  queued.neighbours = {waiter};
  EXPECT_TRUE(queued.stallFor(5).requests.empty());

  Driver granted;
  granted.neighbours = {waiter};
  granted.self.granted = true;
  EXPECT_EQ(granted.stallFor(5).requests.size(), 1u);
}

// Waiting agents never count as stalled, so the agent granted the corridor they wait for has no
// stalled partner among them: next to its queue it needs none.
TEST(FallbackTrigger, TheGrantedAgentNeedsNoStalledPartnerNextToItsQueue) {
  AgentState waiter;
  waiter.id = 7;
  waiter.position = Vec2(6.5, 5.5);
  waiter.mode = AgentMode::kDrift;
  Driver granted;
  granted.neighbours = {waiter};
  granted.self.granted = true;
  EXPECT_EQ(granted.stallFor(5).requests.size(), 1u);
  Driver claimant;
  claimant.neighbours = {waiter};
  EXPECT_TRUE(claimant.stallFor(20).requests.empty());
}

TEST(FallbackTrigger, ParkedAgentsNeverStartOne) {
  Driver d;
  d.self.parked = true;
  d.neighbours = {stalledNeighbour(7, Vec2(6.5, 5.5))};
  const FallbackOutbox out = d.stallFor(20);
  EXPECT_TRUE(out.requests.empty());
  EXPECT_EQ(d.controller.phase(), FallbackPhase::kNone);
}

// A passing neighbour nudges a parked agent just off its goal: it had been waiting there, not
// stuck, and needs a whole slow window off its goal before it may start a group.
TEST(FallbackTrigger, NudgedOffItsGoalAParkedAgentStartsAFreshWindow) {
  Driver d;
  d.self.parked = true;
  d.neighbours = {stalledNeighbour(7, Vec2(6.5, 5.5))};
  EXPECT_TRUE(d.stallFor(20).requests.empty());
  d.self.parked = false;
  EXPECT_TRUE(d.stallFor(4, 20).requests.empty());
  EXPECT_EQ(d.stallFor(1, 24).requests.size(), 1u);
}

// Two agents whose goals lie side by side in a one-cell aisle push each other off in turn, at
// full speed: the steps spent pushed more than a cell off the goal add up across the parking in
// between, until the agent counts as stalled. Nudged by less than a cell, it never does.
TEST(FallbackTrigger, PushedOffItsGoalInTurnsAnAgentStallsWithoutProgress) {
  const auto takeTurns = [](double pushedBy) {
    Driver d;  // window 5: no progress for 20 steps counts as stalled
    d.self.goal = d.self.position;
    d.self.speed = 0.8;
    d.neighbours = {stalledNeighbour(7, Vec2(3.5, 5.5))};
    const Vec2 goal = d.self.goal;
    for (int k = 0; k < 60; ++k) {
      const bool parked = k % 6 < 3;
      d.self.parked = parked;
      d.self.position = parked ? goal : goal + Vec2(pushedBy, 0.0);
      FallbackOutbox out;
      d.step(k, FallbackInbox{}, out);
      if (!out.requests.empty()) return k;
    }
    return -1;
  };
  EXPECT_GT(takeTurns(2.0), 20);
  EXPECT_EQ(takeTurns(0.5), -1);
}

// Granted after a long wait for a corridor, an agent sets off: the steps it waited are left out
// of its speed window, so it stalls only once the steps it did not wait fill a window.
TEST(FallbackTrigger, StepsSpentWaitingForACorridorAreLeftOutOfTheWindow) {
  Driver d;  // window 5
  d.neighbours = {stalledNeighbour(7, Vec2(6.5, 5.5))};
  EXPECT_TRUE(d.stallFor(3).requests.empty());
  d.self.waiting = true;
  EXPECT_TRUE(d.stallFor(20, 3).requests.empty());
  d.self.waiting = false;
  d.self.granted = true;
  EXPECT_TRUE(d.stallFor(1, 23).requests.empty());
  EXPECT_EQ(d.stallFor(1, 24).requests.size(), 1u);
}

TEST(FallbackTrigger, NoStalledNeighbourOrAMovingAgentStartsNothing) {
  Driver alone;
  alone.neighbours = {AgentState{}};  // seen, not stalled
  EXPECT_TRUE(alone.stallFor(20).requests.empty());
  Driver moving;
  moving.self.speed = 0.5;
  moving.neighbours = {stalledNeighbour(7, Vec2(6.5, 5.5))};
  EXPECT_TRUE(moving.stallFor(20).requests.empty());
  Driver grouped;  // a neighbour already in a group does not count
  grouped.neighbours = {stalledNeighbour(7, Vec2(6.5, 5.5))};
  grouped.neighbours[0].fallbackGroup = 3;
  EXPECT_TRUE(grouped.stallFor(20).requests.empty());
}

TEST(FallbackGroup, ANeighbourJoinsAndRelaysOnce) {
  Driver d;
  const FallbackRequest direct{2, FallbackGroupKey{2, 10}, 0};
  FallbackInbox in;
  in.requests = {&direct};
  FallbackOutbox out;
  EXPECT_EQ(d.step(11, in, out).kind, FallbackCommand::Kind::kHold);
  ASSERT_EQ(out.joins.size(), 1u);
  EXPECT_EQ(out.joins[0].recipients, std::vector<std::int32_t>{2});
  EXPECT_EQ(out.joins[0].route, d.route);
  ASSERT_EQ(out.requests.size(), 1u);
  EXPECT_EQ(out.requests[0].hop, 1);
  EXPECT_EQ(out.requests[0].group, direct.group);

  Driver far;  // heard only the relay: joins, passes nothing on
  const FallbackRequest relay{3, FallbackGroupKey{2, 10}, 1};
  in.requests = {&relay};
  out = FallbackOutbox{};
  far.step(12, in, out);
  EXPECT_EQ(out.joins.size(), 1u);
  EXPECT_TRUE(out.requests.empty());
}

TEST(FallbackGroup, MeetingRequestsGoToTheEarlierThenLowerInitiator) {
  Driver d;
  const FallbackRequest a{9, FallbackGroupKey{9, 10}, 0};
  const FallbackRequest b{4, FallbackGroupKey{4, 10}, 0};
  const FallbackRequest c{1, FallbackGroupKey{1, 11}, 0};
  FallbackInbox in;
  in.requests = {&a, &b, &c};
  FallbackOutbox out;
  d.step(12, in, out);
  ASSERT_EQ(out.joins.size(), 1u);
  EXPECT_EQ(out.joins[0].group, b.group);
  // Once in a group, later requests are ignored: one group at a time.
  out = FallbackOutbox{};
  const FallbackRequest e{0, FallbackGroupKey{0, 5}, 0};
  in.requests = {&e};
  d.step(13, in, out);
  EXPECT_TRUE(out.joins.empty());
  EXPECT_EQ(d.controller.group(), 4);
}

TEST(FallbackGroup, AnInitiatorYieldsToAnEarlierGroupAndReleasesItsJoiners) {
  Driver d;
  d.neighbours = {stalledNeighbour(7, Vec2(6.5, 5.5))};
  d.stallFor(5);  // request {5, 4}
  ASSERT_EQ(d.controller.phase(), FallbackPhase::kCollecting);
  FallbackJoin mine;
  mine.sender = 7;
  mine.group = FallbackGroupKey{5, 4};
  const FallbackRequest lower{2, FallbackGroupKey{2, 4}, 0};
  FallbackInbox in;
  in.joins = {&mine};
  in.requests = {&lower};
  FallbackOutbox out;
  d.step(5, in, out);
  EXPECT_EQ(d.controller.group(), 2);
  ASSERT_EQ(out.joins.size(), 1u);
  EXPECT_EQ(out.joins[0].recipients, std::vector<std::int32_t>{2});
  // When its own solve would have been due, its joiner gets a release.
  out = FallbackOutbox{};
  d.step(6, FallbackInbox{}, out);
  EXPECT_TRUE(out.plans.empty());
  d.step(7, FallbackInbox{}, out);
  ASSERT_EQ(out.plans.size(), 1u);
  EXPECT_FALSE(out.plans[0].solved);
  EXPECT_EQ(out.plans[0].recipients, std::vector<std::int32_t>{7});
  EXPECT_FALSE(d.controller.solvePending());
}

TEST(FallbackGroup, ALaterRequestDoesNotMakeAnInitiatorYield) {
  Driver d;
  d.neighbours = {stalledNeighbour(7, Vec2(6.5, 5.5))};
  d.stallFor(5);  // request {5, 4}
  const FallbackRequest later{2, FallbackGroupKey{2, 5}, 0};
  FallbackInbox in;
  in.requests = {&later};
  FallbackOutbox out;
  d.step(5, in, out);
  EXPECT_EQ(d.controller.phase(), FallbackPhase::kCollecting);
  EXPECT_EQ(d.controller.group(), 5);
}

TEST(FallbackGroup, OnlyTheInitiatorSolvesAndItsMembersGetThePlan) {
  Driver leader;
  leader.neighbours = {stalledNeighbour(7, Vec2(6.5, 5.5))};
  leader.stallFor(5);  // request {5, 4}
  FallbackJoin j;
  j.sender = 7;
  j.group = FallbackGroupKey{5, 4};
  j.position = Vec2(6.5, 5.5);
  j.goal = Vec2(1.5, 5.5);
  j.route = {Vec2(1.5, 5.5)};
  FallbackInbox in;
  in.joins = {&j};
  FallbackOutbox out;
  leader.step(6, in, out);
  EXPECT_FALSE(leader.controller.solvePending());
  leader.step(7, FallbackInbox{}, out);
  ASSERT_TRUE(leader.controller.solvePending());
  out = FallbackOutbox{};
  leader.controller.solve(leader.world, 7, out);
  EXPECT_EQ(leader.controller.solves(), 1);
  EXPECT_EQ(leader.controller.solvedMembers(), 2);
  ASSERT_EQ(out.plans.size(), 1u);
  const FallbackPlan plan = out.plans[0];
  EXPECT_TRUE(plan.solved);
  EXPECT_EQ(plan.recipients, std::vector<std::int32_t>{7});
  ASSERT_EQ(plan.paths.size(), 2u);
  EXPECT_EQ(leader.controller.phase(), FallbackPhase::kExecuting);

  // The member executes the plan it was sent; it never solves anything itself.
  Driver member;
  member.self.id = 7;
  member.self.position = j.position;
  const FallbackRequest r{5, j.group, 0};
  in = FallbackInbox{};
  in.requests = {&r};
  out = FallbackOutbox{};
  member.step(5, in, out);
  in = FallbackInbox{};
  in.plans = {&plan};
  out = FallbackOutbox{};
  member.step(8, in, out);
  EXPECT_EQ(member.controller.phase(), FallbackPhase::kExecuting);
  EXPECT_FALSE(member.controller.solvePending());
  EXPECT_EQ(member.controller.solves(), 0);
  ASSERT_EQ(out.progress.size(), 1u);
  EXPECT_EQ(out.progress[0].recipients, std::vector<std::int32_t>{5});
}

TEST(FallbackTimeout, AJoinerWithoutAPlanReturnsToNormal) {
  Driver d;
  const FallbackRequest r{2, FallbackGroupKey{2, 10}, 0};
  FallbackInbox in;
  in.requests = {&r};
  FallbackOutbox out;
  d.step(11, in, out);
  FallbackCommand c;
  std::int64_t k = 12;
  for (; k < 40 && c.kind != FallbackCommand::Kind::kReleased; ++k)
    c = d.step(k, FallbackInbox{}, out);
  EXPECT_EQ(c.kind, FallbackCommand::Kind::kReleased);
  EXPECT_EQ(k - 1, 10 + kFallbackCollectSteps + kFallbackJoinGrace + 1);
}

TEST(FallbackTimeout, AStuckPlanDissolvesAndTheAgentCanTriggerAgain) {
  Driver d;
  // A plan in which this agent must wait for agent 9, who never reports progress.
  FallbackPlan plan;
  plan.group = FallbackGroupKey{9, 0};
  plan.solved = true;
  plan.deadline = 100000;
  const Grid& g = d.world.grid;
  plan.paths = {MemberPath{9, {g.index({6, 5}), g.index({7, 5})}},
                MemberPath{5, {g.index({5, 5}), g.index({6, 5})}}};
  const FallbackRequest r{9, plan.group, 0};
  FallbackInbox in;
  in.requests = {&r};
  FallbackOutbox out;
  d.step(1, in, out);
  in = FallbackInbox{};
  in.plans = {&plan};
  d.step(4, in, out);
  ASSERT_EQ(d.controller.phase(), FallbackPhase::kExecuting);
  FallbackCommand c;
  std::int64_t k = 5;
  for (; k < 1000 && c.kind != FallbackCommand::Kind::kReleased; ++k)
    c = d.step(k, FallbackInbox{}, out);
  EXPECT_EQ(c.kind, FallbackCommand::Kind::kReleased);
  ASSERT_TRUE(d.controller.timedOut());
  EXPECT_EQ(*d.controller.timedOut(), plan.group);
  EXPECT_LE(k, 4 + kFallbackIdleSteps + 3);
  // A fresh window must fill before it may start a group again; then it does.
  d.neighbours = {stalledNeighbour(7, Vec2(6.5, 5.5))};
  out = FallbackOutbox{};
  d.step(k, FallbackInbox{}, out);
  EXPECT_TRUE(out.requests.empty());
  out = d.stallFor(4, k + 1);
  EXPECT_EQ(out.requests.size(), 1u);
}

TEST(FallbackExecution, MembersKeepTheDistanceBystandersKeepFromThem) {
  Params p;
  // What a bystander keeps from a member, as from anyone: both full margins.
  const double bystanders = 2.0 * p.velocityRadius();
  EXPECT_DOUBLE_EQ(memberCombinedRadius(false, p), bystanders);
  EXPECT_DOUBLE_EQ(memberCombinedRadius(true, p), 2.0 * (p.radius + kFallbackSafetyMargin));
  EXPECT_LT(memberCombinedRadius(true, p), bystanders);
}

}  // namespace
}  // namespace corca
