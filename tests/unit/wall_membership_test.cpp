// The wall clock's loss verdict (common/membership/wall_membership.h): gone for the settle time
// is lost for good, with every agent of the process; back in time is not.
#include "common/membership/wall_membership.h"

#include <gtest/gtest.h>

namespace corca::membership {
namespace {

PeerId peer(std::uint8_t n) {
  PeerId p{};
  p[11] = n;
  return p;
}

std::vector<HostedBlock> threeBlocks() {
  return {{0, 2, 100, peer(1)}, {2, 3, 101, peer(2)}, {5, 1, 102, peer(3)}};
}

TEST(WallMembership, AProcessGoneForTheSettleTimeIsLostWithItsAgents) {
  WallMembership m(threeBlocks(), 1.0);
  m.peerGone(peer(2), 10.0);
  EXPECT_TRUE(m.poll(10.5).empty());
  EXPECT_EQ(m.poll(11.0), (std::vector<std::int32_t>{2, 3, 4}));
  EXPECT_TRUE(m.poll(12.0).empty());  // said once
  EXPECT_EQ(m.lost(), (std::vector<std::int32_t>{2, 3, 4}));
  EXPECT_TRUE(m.isLost(3));
  EXPECT_FALSE(m.isLost(5));
  // For good: being rediscovered later does not take it back.
  m.peerBack(peer(2));
  EXPECT_TRUE(m.poll(13.0).empty());
  EXPECT_TRUE(m.isLost(2));
  const auto live = m.live();
  ASSERT_EQ(live.size(), 2U);
  EXPECT_EQ(live[0].first, 0);
  EXPECT_EQ(live[1].first, 5);
}

TEST(WallMembership, AProcessBackWithinTheSettleTimeIsNotLost) {
  WallMembership m(threeBlocks(), 1.0);
  m.peerGone(peer(1), 10.0);
  m.peerBack(peer(1));
  EXPECT_TRUE(m.poll(20.0).empty());
  m.peerGone(peer(1), 20.0);
  m.peerGone(peer(1), 20.8);  // a second report keeps the first time
  EXPECT_EQ(m.poll(21.0), (std::vector<std::int32_t>{0, 1}));
  m.peerGone(peer(9), 0.0);  // not a process of the run
  EXPECT_EQ(m.lost(), (std::vector<std::int32_t>{0, 1}));
}

TEST(WallMembership, TheRunCanEndWhenOnlyTheLostAreAwayFromTheirGoals) {
  WallMembership m(threeBlocks(), 0.5);
  std::vector<bool> atGoal = {true, true, false, false, false, true};
  EXPECT_FALSE(m.onlyLostRemain(atGoal));
  m.peerGone(peer(2), 1.0);
  m.poll(2.0);
  EXPECT_TRUE(m.onlyLostRemain(atGoal));
  atGoal[0] = false;
  EXPECT_FALSE(m.onlyLostRemain(atGoal));
  // Nobody lost: never "only the lost remain", even when everyone is home.
  EXPECT_FALSE(
      WallMembership(threeBlocks(), 0.5).onlyLostRemain({true, true, true, true, true, true}));
}

TEST(WallMembership, AgentsOutsideTheLayoutAreThoseNoBlockHosts) {
  EXPECT_EQ(agentsOutside(6, {{0, 2, 0, peer(1)}, {5, 1, 0, peer(3)}}),
            (std::vector<std::int32_t>{2, 3, 4}));
  EXPECT_TRUE(agentsOutside(6, threeBlocks()).empty());
  // Blocks that reach past the fleet or start below it count only within it.
  EXPECT_EQ(agentsOutside(3, {{-2, 3, 0, peer(1)}, {2, 9, 0, peer(2)}}),
            (std::vector<std::int32_t>{1}));
  EXPECT_EQ(agentsOutside(2, {}), (std::vector<std::int32_t>{0, 1}));
}

}  // namespace
}  // namespace corca::membership
