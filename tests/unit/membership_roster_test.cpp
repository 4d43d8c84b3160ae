// The roster of ready notes (common/membership/roster.h): who is in, and the refusals the
// coordinator and the sim host print for an inconsistent fleet, checked in milliseconds. The
// real-process tests in tests/dds_integration/startup_errors_test.cpp assert the same texts.
#include <gtest/gtest.h>

#include "common/membership/id_list.h"
#include "common/membership/roster.h"
#include "tests/unit/membership_peers.h"

namespace corca::membership {
namespace {

using test::peer;

ReadyNote block(std::int32_t first, std::int32_t count, std::int32_t pid,
                const std::string& run = "r1") {
  return {first, count, run, pid};
}

TEST(MembershipIds, NamesRunsOfAgents) {
  EXPECT_EQ(idList({3}), "agent 3");
  EXPECT_EQ(idList({3, 7, 8, 9}), "agents 3, 7-9");
  EXPECT_EQ(idList({0, 1, 2, 5}), "agents 0-2, 5");
  EXPECT_EQ(blockName(3, 1), "agent 3");
  EXPECT_EQ(blockName(2, 4), "agents 2-5");
  EXPECT_EQ(blockIds(2, 3), (std::vector<std::int32_t>{2, 3, 4}));
}

TEST(MembershipRoster, CompleteOnceEveryAgentIsHosted) {
  Roster roster(4, "r1");
  EXPECT_FALSE(roster.add(block(2, 2, 102), peer(2)));
  EXPECT_FALSE(roster.add(block(0, 1, 100), peer(0)));
  EXPECT_FALSE(roster.agentsComplete());
  EXPECT_EQ(roster.missing(), (std::vector<std::int32_t>{1}));
  EXPECT_FALSE(roster.add(block(1, 1, 101), peer(1)));
  EXPECT_TRUE(roster.agentsComplete());
  EXPECT_TRUE(roster.missing().empty());
  const auto blocks = roster.blocks();
  ASSERT_EQ(blocks.size(), 3u);
  EXPECT_EQ(blocks[0].first, 0);
  EXPECT_EQ(blocks[1].first, 1);
  EXPECT_EQ(blocks[2].first, 2);
  EXPECT_EQ(blocks[2].count, 2);
  EXPECT_EQ(blocks[2].pid, 102);
  EXPECT_EQ(blocks[2].host, peer(2));
}

TEST(MembershipRoster, TheSameNoteAgainChangesNothing) {
  Roster roster(2, "r1");
  EXPECT_FALSE(roster.add(block(0, 1, 100), peer(0)));
  EXPECT_FALSE(roster.add(block(0, 1, 100), peer(0)));
  EXPECT_EQ(roster.blocks().size(), 1u);
  EXPECT_EQ(roster.missing(), (std::vector<std::int32_t>{1}));
}

TEST(MembershipRoster, AgentHostedTwiceIsRefused) {
  Roster roster(4, "r1");
  EXPECT_FALSE(roster.add(block(1, 1, 4711), peer(1)));
  EXPECT_EQ(roster.add(block(1, 1, 4712), peer(9)), "agent 1 is hosted twice (pids 4711 and 4712)");
  // A block overlapping a hosted one names the first agent hosted twice.
  EXPECT_EQ(roster.add(block(0, 3, 4713), peer(8)), "agent 1 is hosted twice (pids 4711 and 4713)");
  // Refused notes leave the roster as it was.
  EXPECT_EQ(roster.blocks().size(), 1u);
  EXPECT_EQ(roster.missing(), (std::vector<std::int32_t>{0, 2, 3}));
}

TEST(MembershipRoster, BlockOutsideThePlanIsRefused) {
  Roster roster(4, "r1");
  EXPECT_EQ(roster.add(block(2, 4, 7), peer(1)),
            "agents 2-5 (pid 7) is not in the plan of 4 agents");
  EXPECT_EQ(roster.add(block(50, 1, 8), peer(2)),
            "agent 50 (pid 8) is not in the plan of 4 agents");
  EXPECT_TRUE(roster.add(block(1, 0, 9), peer(3)));
  EXPECT_TRUE(roster.blocks().empty());
}

TEST(MembershipRoster, ProcessOfAnotherRunIsRefused) {
  Roster roster(4, "r1");
  EXPECT_EQ(roster.add(block(0, 1, 7, "r2"), peer(1)),
            "agent 0 (pid 7) belongs to run r2, not r1: another run shares this DDS domain");
  EXPECT_EQ(roster.add(ReadyNote{-1, 0, "r2", 8}, peer(2)),
            "a sim host (pid 8) belongs to run r2, not r1: another run shares this DDS domain");
  EXPECT_FALSE(roster.simHostSeen());
}

TEST(MembershipRoster, TwoSimHostsAreRefused) {
  Roster roster(1, "r1");
  EXPECT_FALSE(roster.add(ReadyNote{-1, 0, "r1", 5}, peer(5)));
  EXPECT_FALSE(roster.add(ReadyNote{-1, 0, "r1", 5}, peer(5)));  // its note again
  EXPECT_TRUE(roster.simHostSeen());
  EXPECT_EQ(roster.add(ReadyNote{-1, 0, "r1", 6}, peer(6)), "two sim hosts run on this DDS domain");
}

TEST(MembershipRoster, NeverReadyNamesExactlyTheMissing) {
  Roster roster(3, "r1");
  EXPECT_FALSE(roster.add(block(0, 1, 1), peer(0)));
  EXPECT_FALSE(roster.add(block(2, 1, 3), peer(2)));
  EXPECT_EQ(neverReadyText(roster.missing(), 178),
            "agent 1 never reported ready on DDS domain 178");
  EXPECT_EQ(neverReadyText({3, 7, 8, 9}, 5), "agents 3, 7-9 never reported ready on DDS domain 5");
}

}  // namespace
}  // namespace corca::membership
