// An agent process's rules for following the ticks (common/membership/tick_follower.h), fed by
// hand: which tick it starts at, which it takes, and the refusals that end it. The real-process
// tests of tests/dds_integration assert the same texts for the refusals they provoke.
#include <gtest/gtest.h>

#include "common/membership/tick_follower.h"
#include "tests/unit/membership_peers.h"

namespace corca::membership {
namespace {

using test::peer;

// Agents 0, 1-2 and 3 hosted by peers 1, 2, 3; two bundles due to each.
TickView layout(std::int64_t step, PeerId hostOfThree = peer(3)) {
  return {step, false, {0, 1, 3}, {peer(1), peer(2), hostOfThree}, {2, 2, 1}};
}

TEST(MembershipTick, NotInThePlan) {
  EXPECT_EQ(notInPlanText(50, 1, 4), "agent 50: not in the plan, which has 4 agents (0-3)");
  EXPECT_EQ(notInPlanText(2, 4, 4), "agents 2-5: not in the plan, which has 4 agents (0-3)");
}

TEST(MembershipTick, StartsAtTheFirstTickThatNamesItsHost) {
  TickFollower f(3, 1, peer(3), 7, 2.0);
  f.beginWait(0.0);
  EXPECT_TRUE(f.startsAt(layout(0)));
  TickFollower other(3, 1, peer(4), 7, 2.0);
  other.beginWait(0.0);
  EXPECT_FALSE(other.startsAt(layout(12)));  // a restart: the ticks still name the old host
  EXPECT_TRUE(other.startsAt(layout(13, peer(4))));
  TickView stop = layout(20);
  stop.stop = true;
  EXPECT_TRUE(other.startsAt(stop));
}

TEST(MembershipTick, DuplicateIsNotTakenBack) {
  TickFollower f(3, 1, peer(4), 7, 2.0);
  f.beginWait(10.0);
  EXPECT_FALSE(f.startsAt(layout(12)));
  EXPECT_FALSE(f.firstTickOverdue(12.0));
  EXPECT_EQ(f.firstTickOverdue(12.1),
            "agent 3: the run is under way and the sim host has not taken agent 3 back (another "
            "process still hosts them: a duplicate, or one whose lease has not run out yet)");
}

TEST(MembershipTick, NoSimHostBeforeStepZero) {
  TickFollower f(1, 2, peer(2), 7, 2.0);
  f.beginWait(0.0);
  EXPECT_EQ(f.firstTickOverdue(2.5),
            "agents 1-2: no tick for step 0 within the wait (no sim host on DDS domain 7?)");
}

TEST(MembershipTick, TakesTheTickOfItsStep) {
  TickFollower f(0, 1, peer(1), 7, 2.0);
  using Next = TickFollower::Next;
  EXPECT_EQ(f.next(layout(4), 5), Next::kSkip);
  EXPECT_EQ(f.next(layout(5), 5), Next::kTake);
  TickView stop = layout(3);
  stop.stop = true;
  EXPECT_EQ(f.next(stop, 5), Next::kTake);
  EXPECT_EQ(f.next(layout(6), 5), Next::kAhead);
  EXPECT_EQ(f.aheadText(layout(6), 5), "agent 0: the sim host is ahead (tick 6, expected 5)");
}

TEST(MembershipTick, WaitForATickEnds) {
  TickFollower f(0, 1, peer(1), 9, 2.0);
  f.beginWait(0.0);
  EXPECT_FALSE(f.tickOverdue(1.0, 5, false));
  EXPECT_EQ(f.tickOverdue(2.1, 5, false), "agent 0: no sim host on DDS domain 9");
  f.beginWait(10.0);
  EXPECT_FALSE(f.tickOverdue(10.5, 5, true));
  EXPECT_EQ(f.tickOverdue(12.5, 5, true), "agent 0: no tick for step 5 within the wait");
  f.beginWait(20.0);
  EXPECT_FALSE(f.tickOverdue(20.1, 6, true));
  EXPECT_EQ(f.tickOverdue(20.2, 6, false), "agent 0: the sim host vanished");
}

TEST(MembershipTick, BundlesDueAndTheBlockHandedAway) {
  TickFollower f(1, 2, peer(2), 7, 2.0);
  const TickFollower::Due due = f.due(layout(4));
  EXPECT_FALSE(due.refusal);
  EXPECT_EQ(due.count, 2);
  TickFollower replaced(3, 1, peer(4), 7, 2.0);
  EXPECT_EQ(replaced.due(layout(4)).refusal,
            "agent 3: the sim host handed these agents to another process (a restart of this "
            "one?)");
  TickFollower unknown(5, 1, peer(5), 7, 2.0);
  EXPECT_EQ(unknown.due(layout(4)).refusal, "agent 5: the sim host does not know this process");
}

TEST(MembershipTick, NeighbourBundlesOverdue) {
  TickFollower f(1, 2, peer(2), 7, 2.0);
  f.beginWait(3.0);
  EXPECT_FALSE(f.bundlesOverdue(5.0, 4, 1, 2));
  EXPECT_EQ(f.bundlesOverdue(5.5, 4, 1, 2),
            "agents 1-2: step 4: 1 of 2 neighbour bundles arrived within the wait");
}

}  // namespace
}  // namespace corca::membership
