// CheckDependency's claims (corridor_tracker.h): when a claim is dated and when it is re-dated,
// when a grant is given up, passing a corridor again after being pushed back through it, and how
// an agent parked inside a corridor lets a claim past.
#include "common/policy/corridor_tracker.h"

#include <gtest/gtest.h>

#include "tests/unit/test_grids.h"

namespace corca {
namespace {

// Two 3 x 5 rooms joined by a one-cell door, crossed from left to right along the middle row.
struct DoorCrossing {
  DoorCrossing() : world(test::twoRoomsWithADoor(), Params{}) {
    for (int x = 1; x <= 7; ++x) plan.guidance.push_back(Cell{x, 3});
    plan.traversals = corridorTraversals(world.corridors, plan.guidance);
  }

  Vec2 at(int x) const { return world.grid.centre(Cell{x, 3}); }
  int door() const { return world.corridors.corridorAt(Cell{4, 3}); }
  CorridorToken token(std::int32_t agent, int direction, std::int64_t claimStep,
                      TokenStatus status = TokenStatus::kClaim) const {
    return CorridorToken{agent, door(), static_cast<std::int8_t>(direction), claimStep, status};
  }
  // Someone waiting for the door from the left, next to the cell at x: the queue this agent joins.
  AgentState waitingAt(Vec2 position) const {
    AgentState s;
    s.id = 9;
    s.position = position;
    s.mode = AgentMode::kDrift;
    s.waitingCorridor = door();
    s.waitingDirection = static_cast<std::int8_t>(plan.traversals.front().direction);
    return s;
  }

  StaticWorld world;
  AgentPlan plan;
};

// The verdicts a bus would hand over: the rule applied to the tokens delivered this step.
struct DigestVerdicts : ClaimVerdicts {
  DigestVerdicts(const std::vector<CorridorToken>& seen, int corridor)
      : tokens(seen), digest(seen, corridor) {}
  Grant evaluate(const CorridorToken& mine, std::int64_t step, std::int64_t limit) const override {
    return digest.evaluate(mine, step, limit);
  }
  std::optional<std::int8_t> clearingEnd(const CorridorToken& parked) const override {
    return corca::clearingEnd(parked, tokens);
  }
  std::vector<CorridorToken> tokens;
  ClaimDigest digest;
};

TEST(CorridorTracker, ClaimAtTheCorridorIsDatedByItsStepAndKeepsItsDate) {
  DoorCrossing f;
  ASSERT_EQ(f.plan.traversals.size(), 1u);
  const int direction = f.plan.traversals.front().direction;
  CorridorTracker tracker(0, f.plan);
  const auto first = tracker.update(f.world, 5, f.at(3), false, nullptr, {});
  ASSERT_TRUE(first.token);
  EXPECT_EQ(first.token->claimStep, 5);
  // An earlier opposite claim makes it wait; its own claim keeps the date everyone has seen.
  const std::vector<CorridorToken> seen = {f.token(1, 1 - direction, 2), *first.token};
  const DigestVerdicts verdicts(seen, f.door());
  const auto second = tracker.update(f.world, 6, f.at(3), false, &verdicts, {});
  EXPECT_TRUE(second.wait);
  ASSERT_TRUE(second.token);
  EXPECT_EQ(second.token->claimStep, 5);
}

TEST(CorridorTracker, ClaimBehindTheQueueIsDatedByArrivalAndReDatedWhileItWaits) {
  DoorCrossing f;
  const int direction = f.plan.traversals.front().direction;
  CorridorTracker tracker(0, f.plan);
  // Three metres from the door, it claims only because it joins someone waiting there.
  const Vec2 back = f.at(1);
  const AgentState queue = f.waitingAt(back + Vec2(0.8, 0.0));
  const auto first = tracker.update(f.world, 10, back, false, nullptr, {&queue});
  ASSERT_TRUE(first.token);
  EXPECT_EQ(first.token->claimStep, 10 + 30);  // 3 m at 1 m/s in steps of 0.1 s
  // A later claimant standing at the door precedes it; waiting, it is dated afresh.
  const std::vector<CorridorToken> seen = {f.token(1, direction, 11), *first.token};
  const DigestVerdicts verdicts(seen, f.door());
  const auto second = tracker.update(f.world, 11, back, false, &verdicts, {&queue});
  EXPECT_TRUE(second.wait);
  ASSERT_TRUE(second.token);
  EXPECT_EQ(second.token->claimStep, 11 + 30);
  // Granted (nobody else claims), the date is frozen: others wait for it by that date.
  const auto third = tracker.update(f.world, 12, back, false, nullptr, {&queue});
  EXPECT_FALSE(third.wait);
  ASSERT_TRUE(third.token);
  EXPECT_EQ(third.token->status, TokenStatus::kGranted);
  EXPECT_EQ(third.token->claimStep, 11 + 30);
}

TEST(CorridorTracker, AGrantedAgentThatGetsNoNearerGivesTheGrantUpAndClaimsAfresh) {
  DoorCrossing f;
  CorridorTracker tracker(0, f.plan);
  const Vec2 mouth = f.at(3);
  ASSERT_TRUE(tracker.update(f.world, 0, mouth, false, nullptr, {}).token);
  const auto granted = tracker.update(f.world, 1, mouth, false, nullptr, {});
  ASSERT_TRUE(granted.token);
  ASSERT_EQ(granted.token->status, TokenStatus::kGranted);
  // Held where it stands (the crowd at the mouth), it keeps the grant for a while...
  std::int64_t step = 2;
  for (; step < 100; ++step) {
    const auto held = tracker.update(f.world, step, mouth, false, nullptr, {});
    ASSERT_EQ(held.token->status, TokenStatus::kGranted) << step;
    ASSERT_FALSE(held.wait);
  }
  // ...then gives it up, claims again dated now, and waits behind the claims already there.
  const auto given = tracker.update(f.world, 101, mouth, false, nullptr, {});
  ASSERT_TRUE(given.token);
  EXPECT_EQ(given.token->status, TokenStatus::kClaim);
  EXPECT_EQ(given.token->claimStep, 101);
  EXPECT_TRUE(given.wait);
  EXPECT_FALSE(tracker.awaitingEntry());
}

TEST(CorridorTracker, AGrantedAgentGettingNearerKeepsItsGrant) {
  DoorCrossing f;
  CorridorTracker tracker(0, f.plan);
  // Granted from the back of the room, it works its way to the door slowly, half a metre
  // at a time, each well within the patience.
  Vec2 position = f.at(1) + Vec2(-0.4, 0.0);
  const AgentState queue = f.waitingAt(position + Vec2(0.8, 0.0));
  ASSERT_TRUE(tracker.update(f.world, 0, position, false, nullptr, {&queue}).token);
  for (std::int64_t step = 1; step < 400; ++step) {
    if (step % 80 == 0) position += Vec2(0.6, 0.0);
    if (f.world.corridors.corridorAt(f.world.grid.cellAt(position)) >= 0) break;
    const auto out = tracker.update(f.world, step, position, false, nullptr, {&queue});
    ASSERT_TRUE(out.token);
    ASSERT_EQ(out.token->status, TokenStatus::kGranted) << step;
  }
}

// Through the door and out on the right, then swept back through it by the other direction's
// stream: it claims the door again, the way it first passed it, before heading back.
TEST(CorridorTracker, PushedBackThroughADoorItHadPassedItClaimsTheDoorAgain) {
  DoorCrossing f;
  const int direction = f.plan.traversals.front().direction;
  CorridorTracker tracker(0, f.plan);
  ASSERT_TRUE(tracker.update(f.world, 0, f.at(3), false, nullptr, {}).token);
  ASSERT_EQ(tracker.update(f.world, 1, f.at(3), false, nullptr, {}).token->status,
            TokenStatus::kGranted);
  ASSERT_EQ(tracker.update(f.world, 2, f.at(4), false, nullptr, {}).token->status,
            TokenStatus::kEntered);
  ASSERT_TRUE(tracker.update(f.world, 3, f.at(5), false, nullptr, {}).token);
  EXPECT_FALSE(tracker.update(f.world, 4, f.at(6), false, nullptr, {}).token);
  EXPECT_EQ(tracker.corridorToHear(), -1);

  const auto back = tracker.update(f.world, 20, f.at(3), false, nullptr, {});
  ASSERT_TRUE(back.token);
  EXPECT_EQ(back.token->corridor, f.door());
  EXPECT_EQ(back.token->direction, direction);
  EXPECT_EQ(back.token->status, TokenStatus::kClaim);
  EXPECT_EQ(tracker.corridorToHear(), f.door());
  // An opposite claim that came first makes it wait on this side, as any claimant.
  const std::vector<CorridorToken> seen = {f.token(1, 1 - direction, 15), *back.token};
  const DigestVerdicts verdicts(seen, f.door());
  EXPECT_TRUE(tracker.update(f.world, 21, f.at(3), false, &verdicts, {}).wait);
  // Through again, it is done with the door.
  ASSERT_EQ(tracker.update(f.world, 40, f.at(3), false, nullptr, {}).token->status,
            TokenStatus::kGranted);
  ASSERT_EQ(tracker.update(f.world, 41, f.at(4), false, nullptr, {}).token->status,
            TokenStatus::kEntered);
  EXPECT_FALSE(tracker.update(f.world, 42, f.at(6), false, nullptr, {}).token);
  EXPECT_EQ(tracker.corridorToHear(), -1);
}

// Out of the door, an agent still holds it from the cell beyond the exit, where the first of the
// other direction would otherwise meet it head-on; past that cell it lets go.
TEST(CorridorTracker, LeavingTheDoorItHoldsItUntilPastTheCellBeyondTheExit) {
  DoorCrossing f;
  f.plan.guidance.push_back(Cell{7, 2});  // its goal lies beyond that cell
  CorridorTracker tracker(0, f.plan);
  ASSERT_TRUE(tracker.update(f.world, 0, f.at(3), false, nullptr, {}).token);
  ASSERT_TRUE(tracker.update(f.world, 1, f.at(3), false, nullptr, {}).token);
  ASSERT_EQ(tracker.update(f.world, 2, f.at(4), false, nullptr, {}).token->status,
            TokenStatus::kEntered);
  const auto beyond = tracker.update(f.world, 3, f.at(5), false, nullptr, {});
  ASSERT_TRUE(beyond.token);
  EXPECT_EQ(beyond.token->status, TokenStatus::kEntered);
  EXPECT_FALSE(beyond.wait);
  EXPECT_FALSE(tracker.update(f.world, 4, f.at(6), false, nullptr, {}).token);

  // With its goal in that cell it lets go on leaving the door: it would hold it for good.
  DoorCrossing g;
  g.plan.guidance.resize(5);  // (1, 3) to (5, 3)
  g.plan.traversals = corridorTraversals(g.world.corridors, g.plan.guidance);
  CorridorTracker parking(0, g.plan);
  ASSERT_TRUE(parking.update(g.world, 0, g.at(3), false, nullptr, {}).token);
  ASSERT_TRUE(parking.update(g.world, 1, g.at(3), false, nullptr, {}).token);
  ASSERT_TRUE(parking.update(g.world, 2, g.at(4), false, nullptr, {}).token);
  EXPECT_FALSE(parking.update(g.world, 3, g.at(5) + Vec2(0.0, 0.3), false, nullptr, {}).token);
}

// An agent whose goal is the door itself, come from the left room.
AgentPlan plannedIntoTheDoor(const StaticWorld& world) {
  AgentPlan plan;
  for (int x = 1; x <= 4; ++x) plan.guidance.push_back(Cell{x, 3});
  plan.traversals = corridorTraversals(world.corridors, plan.guidance);
  return plan;
}

TEST(CorridorTracker, ParkedInTheDoorItClearsOutForAClaimAndComesBackAfterIt) {
  DoorCrossing f;
  CorridorTracker tracker(0, plannedIntoTheDoor(f.world));
  // Parked, it announces its cell and listens to the door's tokens.
  const auto parked = tracker.update(f.world, 10, f.at(4), true, nullptr, {});
  ASSERT_TRUE(parked.token);
  EXPECT_EQ(parked.token->status, TokenStatus::kParked);
  EXPECT_EQ(parked.token->corridor, f.door());
  EXPECT_EQ(parked.token->reach, 0);
  EXPECT_EQ(tracker.corridorToHear(), f.door());
  // A claim from the right room must pass its cell: it clears out into the right room, ahead of
  // that claim (dated -1, it is inside), moving the opposite way.
  const CorridorToken fromTheRight = f.token(1, 1, 8);
  const DigestVerdicts claimed({fromTheRight, *parked.token}, f.door());
  const auto clearing = tracker.update(f.world, 11, f.at(4), true, &claimed, {});
  ASSERT_TRUE(clearing.token);
  EXPECT_EQ(clearing.token->status, TokenStatus::kEntered);
  EXPECT_EQ(clearing.token->direction, 0);
  EXPECT_EQ(clearing.token->claimStep, -1);
  ASSERT_TRUE(clearing.target);
  EXPECT_EQ(f.world.grid.cellAt(*clearing.target), (Cell{5, 3}));
  // Out, it holds back without a claim while the claimant is still outside...
  const auto deferring = tracker.update(f.world, 12, f.at(5), false, &claimed, {});
  EXPECT_FALSE(deferring.token);
  EXPECT_TRUE(deferring.wait);
  // ...and claims its way back in once the claimant is inside, from the side it left by.
  const DigestVerdicts entered({f.token(1, 1, 8, TokenStatus::kEntered)}, f.door());
  const auto back = tracker.update(f.world, 13, f.at(5), false, &entered, {});
  ASSERT_TRUE(back.token);
  EXPECT_EQ(back.token->status, TokenStatus::kClaim);
  EXPECT_EQ(back.token->direction, 1);
  EXPECT_EQ(back.token->claimStep, 13);
  EXPECT_TRUE(back.token->stops);
  EXPECT_EQ(back.token->reach, 0);
}

TEST(CorridorTracker, ParkedInTheDoorItStaysForAClaimThatDoesNotPassIt) {
  // A corridor three cells long; parked in its middle cell, a claim from the left that stops
  // in the first cell is no reason to move.
  const StaticWorld world(test::gridFromRows({
                              "@@@@@@@@@@@",
                              "@...@@@...@",
                              "@.........@",
                              "@...@@@...@",
                              "@@@@@@@@@@@",
                          }),
                          Params{});
  AgentPlan plan;
  for (int x = 9; x >= 5; --x) plan.guidance.push_back(Cell{x, 2});
  plan.traversals = corridorTraversals(world.corridors, plan.guidance);
  CorridorTracker tracker(0, plan);
  const int corridor = world.corridors.corridorAt(Cell{5, 2});
  const auto parked = tracker.update(world, 10, world.grid.centre(Cell{5, 2}), true, nullptr, {});
  ASSERT_TRUE(parked.token);
  ASSERT_EQ(parked.token->status, TokenStatus::kParked);
  CorridorToken shortOfIt{1, corridor, 0, 8, TokenStatus::kClaim, 0, true};
  const DigestVerdicts claimed({shortOfIt, *parked.token}, corridor);
  const auto still = tracker.update(world, 11, world.grid.centre(Cell{5, 2}), true, &claimed, {});
  ASSERT_TRUE(still.token);
  EXPECT_EQ(still.token->status, TokenStatus::kParked);
  EXPECT_FALSE(still.target);
}

}  // namespace
}  // namespace corca
