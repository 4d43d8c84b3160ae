// The sim host's run membership (common/membership/run_membership.h) fed by hand: bundles,
// ready notes, peers gone and back, and the time as a number. Each rule the real-process tests
// of tests/dds_integration (loss_test, restart_test) check by killing processes and waiting out
// leases is checked here in milliseconds, with a wall clock in seconds or a step counter.
#include <gtest/gtest.h>

#include "common/membership/run_membership.h"
#include "tests/unit/membership_peers.h"

namespace corca::membership {
namespace {

using Kind = StepActions::Fill::Kind;

using test::peer;

// Three blocks: agent 0 (peer 1), agents 1-2 (peer 2), agent 3 (peer 3); settle 1, wait 10.
RunMembership threeBlocks(bool tolerateLoss = false, Timing timing = {1.0, 10.0, "s"}) {
  return RunMembership({{1, 2, 12, peer(2)}, {0, 1, 11, peer(1)}, {3, 1, 13, peer(3)}}, "r1",
                       std::move(timing), tolerateLoss);
}

void allSend(RunMembership& m, std::int64_t step) {
  EXPECT_EQ(m.bundleSeen(0, step, peer(1)), RunMembership::Fate::kHosted);
  EXPECT_EQ(m.bundleSeen(1, step, peer(2)), RunMembership::Fate::kHosted);
  EXPECT_EQ(m.bundleSeen(3, step, peer(3)), RunMembership::Fate::kHosted);
}

TEST(MembershipRun, StepIsCompleteWhenEveryBlocksBundleIsIn) {
  RunMembership m = threeBlocks();
  ASSERT_EQ(m.blocks().size(), 3u);
  EXPECT_EQ(m.blocks()[0].first, 0);  // sorted by first agent
  m.beginStep(0, 0.0);
  EXPECT_EQ(m.bundleSeen(0, 0, peer(1)), RunMembership::Fate::kHosted);
  EXPECT_EQ(m.bundleSeen(1, 0, peer(2)), RunMembership::Fate::kHosted);
  StepActions a = m.poll(0.1, false);
  EXPECT_FALSE(a.complete);
  EXPECT_FALSE(a.abort);
  EXPECT_EQ(m.bundleSeen(3, 0, peer(3)), RunMembership::Fate::kHosted);
  a = m.poll(0.2, false);
  EXPECT_TRUE(a.complete);
  EXPECT_TRUE(a.fills.empty());
}

// Delivery may be late or early: a bundle counts for its own step whenever it comes, and one of
// a step already complete is stale.
TEST(MembershipRun, BundlesCountForTheirOwnStep) {
  RunMembership m = threeBlocks();
  m.beginStep(1, 0.0);
  allSend(m, 2);  // early: next step's
  EXPECT_FALSE(m.poll(0.0, false).complete);
  EXPECT_EQ(m.bundleSeen(0, 0, peer(1)), RunMembership::Fate::kStale);
  allSend(m, 1);
  EXPECT_TRUE(m.poll(0.0, false).complete);
  m.beginStep(2, 0.0);
  EXPECT_TRUE(m.poll(0.0, false).complete);
  EXPECT_EQ(m.bundleSeen(7, 2, peer(1)), RunMembership::Fate::kUnknown);
}

TEST(MembershipRun, BundleFromAnotherPeerIsAStrangersAndDoesNotCount) {
  RunMembership m = threeBlocks();
  m.beginStep(0, 0.0);
  EXPECT_EQ(m.bundleSeen(0, 0, peer(1)), RunMembership::Fate::kHosted);
  EXPECT_EQ(m.bundleSeen(1, 0, peer(9)), RunMembership::Fate::kStranger);
  EXPECT_EQ(m.bundleSeen(3, 0, peer(3)), RunMembership::Fate::kHosted);
  EXPECT_FALSE(m.poll(0.0, false).complete);
}

// A late block whose peer has been gone for half a lease (settle) is lost; before that, or with
// its bundle in, or once its peer is back, it is not.
TEST(MembershipRun, LateBlockIsLostOnceItsPeerHasBeenGoneForSettle) {
  RunMembership m = threeBlocks();
  m.beginStep(5, 100.0);
  EXPECT_EQ(m.bundleSeen(0, 5, peer(1)), RunMembership::Fate::kHosted);
  EXPECT_EQ(m.bundleSeen(1, 5, peer(2)), RunMembership::Fate::kHosted);
  m.peerGone(peer(3), 100.2);
  m.peerGone(peer(3), 100.9);  // reported again: gone since the first report
  StepActions a = m.poll(101.1, false);
  EXPECT_TRUE(a.lostNow.empty());
  EXPECT_FALSE(a.abort);
  a = m.poll(101.2, false);
  EXPECT_EQ(a.lostNow, (std::vector<std::int32_t>{3}));
  ASSERT_TRUE(a.abort);
  EXPECT_EQ(a.abort->reason, "agent_lost");
  EXPECT_EQ(a.abort->detail, "agent 3 vanished (DDS lease expired)");
  EXPECT_EQ(a.abort->lost, (std::vector<std::int32_t>{3}));
  EXPECT_EQ(m.lost(), (std::vector<std::int32_t>{3}));
  EXPECT_TRUE(m.blocks()[2].lost);
}

TEST(MembershipRun, GonePeerWhoseBundleCameIsNotLost) {
  RunMembership m = threeBlocks();
  m.beginStep(5, 0.0);
  m.peerGone(peer(3), 0.0);
  allSend(m, 5);
  const StepActions a = m.poll(5.0, false);
  EXPECT_TRUE(a.complete);
  EXPECT_TRUE(a.lostNow.empty());
}

TEST(MembershipRun, PeerBackBeforeSettleIsNotLost) {
  RunMembership m = threeBlocks();
  m.beginStep(5, 0.0);
  m.peerGone(peer(2), 0.0);
  m.peerBack(peer(2));
  const StepActions a = m.poll(5.0, false);
  EXPECT_TRUE(a.lostNow.empty());
  EXPECT_FALSE(a.abort);
  EXPECT_FALSE(a.complete);
}

// With losses tolerated the lost block gets a ghost bundle at every step (once per step), and the
// run is over when everyone else has arrived.
TEST(MembershipRun, ToleratedLossGivesTheLostBlockAGhostEveryStep) {
  RunMembership m = threeBlocks(true);
  m.beginStep(5, 0.0);
  EXPECT_EQ(m.bundleSeen(0, 5, peer(1)), RunMembership::Fate::kHosted);
  EXPECT_EQ(m.bundleSeen(3, 5, peer(3)), RunMembership::Fate::kHosted);
  m.peerGone(peer(2), 0.0);
  StepActions a = m.poll(1.0, false);
  EXPECT_FALSE(a.abort);
  EXPECT_EQ(a.lostNow, (std::vector<std::int32_t>{1, 2}));
  ASSERT_EQ(a.fills.size(), 1u);
  EXPECT_EQ(a.fills[0].first, 1);
  EXPECT_EQ(a.fills[0].kind, Kind::kGhost);
  EXPECT_TRUE(a.complete);
  EXPECT_TRUE(m.poll(1.1, false).fills.empty());  // one ghost per step

  m.beginStep(6, 2.0);
  EXPECT_EQ(m.bundleSeen(0, 6, peer(1)), RunMembership::Fate::kHosted);
  a = m.poll(2.0, false);
  ASSERT_EQ(a.fills.size(), 1u);
  EXPECT_EQ(a.fills[0].first, 1);
  EXPECT_FALSE(a.complete);  // agent 3's bundle is still due
  EXPECT_EQ(m.bundleSeen(3, 6, peer(3)), RunMembership::Fate::kHosted);
  EXPECT_TRUE(m.poll(2.1, false).complete);

  EXPECT_FALSE(m.onlyLostRemain({true, false, false, false}));
  const auto end = m.onlyLostRemain({true, false, false, true});
  ASSERT_TRUE(end);
  EXPECT_EQ(end->reason, "arrived_except_lost");
  EXPECT_EQ(end->detail, "agents 1-2 lost; the rest arrived");
}

TEST(MembershipRun, NothingLostMeansNoLossEnding) {
  RunMembership m = threeBlocks(true);
  EXPECT_FALSE(m.onlyLostRemain({true, true, true, true}));
  RunMembership strict = threeBlocks(false);
  EXPECT_FALSE(strict.onlyLostRemain({true, true, true, true}));
}

TEST(MembershipRun, SilentBlockTimesOutAfterTheWait) {
  RunMembership m = threeBlocks(false, {1.0, 2.5, "s"});
  m.beginStep(7, 10.0);
  EXPECT_EQ(m.bundleSeen(0, 7, peer(1)), RunMembership::Fate::kHosted);
  EXPECT_FALSE(m.poll(12.5, false).abort);
  const StepActions a = m.poll(12.6, false);
  ASSERT_TRUE(a.abort);
  EXPECT_EQ(a.abort->reason, "agent_timeout");
  EXPECT_EQ(a.abort->detail, "agents 1-3 sent no state for step 7 within 2.5 s");
  EXPECT_TRUE(a.abort->lost.empty());
}

// The same rules with a step counter for a clock: settle and wait are counted in steps.
TEST(MembershipRun, StepCounterClock) {
  RunMembership m = threeBlocks(false, {2, 3, "steps"});
  m.beginStep(0, 0);
  m.peerGone(peer(1), 0);
  EXPECT_EQ(m.bundleSeen(1, 0, peer(2)), RunMembership::Fate::kHosted);
  EXPECT_FALSE(m.poll(1, false).abort);
  const StepActions a = m.poll(2, false);
  ASSERT_TRUE(a.abort);
  EXPECT_EQ(a.abort->detail, "agent 0 vanished (DDS lease expired)");

  RunMembership t = threeBlocks(false, {2, 3, "steps"});
  t.beginStep(4, 4);
  const StepActions late = t.poll(8, false);
  ASSERT_TRUE(late.abort);
  EXPECT_EQ(late.abort->detail, "agents 0-3 sent no state for step 4 within 3 steps");
}

TEST(MembershipRun, InterruptedWhileWaiting) {
  RunMembership m = threeBlocks();
  m.beginStep(3, 0.0);
  const StepActions a = m.poll(0.0, true);
  ASSERT_TRUE(a.abort);
  EXPECT_EQ(a.abort->reason, "interrupted");
  EXPECT_EQ(a.abort->detail, "the sim host was stopped");
  // A complete step is not interrupted: it is carried out.
  RunMembership done = threeBlocks();
  done.beginStep(3, 0.0);
  allSend(done, 3);
  EXPECT_TRUE(done.poll(0.0, true).complete);
}

TEST(MembershipRun, ReadyNotesMidRun) {
  RunMembership m = threeBlocks();
  using A = RunMembership::Announcement;
  EXPECT_EQ(m.announce({0, 1, "r1", 11}, peer(1)), A::kRepeat);
  EXPECT_EQ(m.announce({-1, 0, "r1", 10}, peer(10)), A::kRepeat);
  EXPECT_EQ(m.announce({0, 1, "r2", 21}, peer(21)), A::kForeign);
  EXPECT_EQ(m.announce({1, 1, "r1", 22}, peer(22)), A::kForeign);  // not a block of the run
  EXPECT_EQ(m.announce({5, 1, "r1", 23}, peer(23)), A::kForeign);
  EXPECT_EQ(m.announce({3, 1, "r1", 24}, peer(24)), A::kCandidate);
}

// A second process for a block whose host is alive is a duplicate: it never takes over, its
// bundles do not count, and the run goes on with the old host.
TEST(MembershipRun, DuplicateIsNeverTakenBack) {
  RunMembership m = threeBlocks();
  m.beginStep(4, 0.0);
  EXPECT_EQ(m.announce({3, 1, "r1", 99}, peer(9)), RunMembership::Announcement::kCandidate);
  EXPECT_EQ(m.bundleSeen(3, 4, peer(9)), RunMembership::Fate::kStranger);
  allSend(m, 4);
  const StepActions a = m.poll(0.5, false);
  EXPECT_TRUE(a.complete);
  EXPECT_TRUE(a.rejoined.empty());
  EXPECT_EQ(m.blocks()[2].host, peer(3));
  EXPECT_TRUE(m.rejoined().empty());
}

// Restarted within the lease: the old peer is gone from discovery but not yet lost; the newcomer
// takes the block at once, and its agents stand still for the step (a ghost).
TEST(MembershipRun, RestartTakesTheBlockOnceTheOldPeerIsGone) {
  RunMembership m = threeBlocks();
  m.beginStep(4, 0.0);
  EXPECT_EQ(m.bundleSeen(0, 4, peer(1)), RunMembership::Fate::kHosted);
  EXPECT_EQ(m.bundleSeen(1, 4, peer(2)), RunMembership::Fate::kHosted);
  EXPECT_EQ(m.announce({3, 1, "r1", 99}, peer(9)), RunMembership::Announcement::kCandidate);
  StepActions a = m.poll(0.1, false);
  EXPECT_TRUE(a.rejoined.empty());  // the old host is still there
  m.peerGone(peer(3), 0.2);
  a = m.poll(0.3, false);  // well before settle: not lost, replaced
  EXPECT_TRUE(a.lostNow.empty());
  ASSERT_EQ(a.rejoined.size(), 1u);
  EXPECT_EQ(a.rejoined[0].ids, (std::vector<std::int32_t>{3}));
  EXPECT_EQ(a.rejoined[0].pid, 99);
  ASSERT_EQ(a.fills.size(), 1u);
  EXPECT_EQ(a.fills[0].first, 3);
  EXPECT_EQ(a.fills[0].kind, Kind::kGhost);
  EXPECT_TRUE(a.complete);
  EXPECT_EQ(m.blocks()[2].host, peer(9));
  EXPECT_EQ(m.blocks()[2].pid, 99);
  EXPECT_EQ(m.rejoined(), (std::vector<std::int32_t>{3}));
  // From now on the newcomer's bundles count and the old writer's do not.
  m.beginStep(5, 1.0);
  EXPECT_EQ(m.bundleSeen(3, 5, peer(3)), RunMembership::Fate::kStranger);
  EXPECT_EQ(m.bundleSeen(3, 5, peer(9)), RunMembership::Fate::kHosted);
}

// Taken back at step 0 (the old process died before the run stepped), the newcomer's own first
// bundle, seen while it was a stranger, is the step's bundle: no ghost.
TEST(MembershipRun, RestartAtStepZeroKeepsItsOwnEarlyBundle) {
  RunMembership m = threeBlocks();
  m.beginStep(0, 0.0);
  EXPECT_EQ(m.announce({3, 1, "r1", 99}, peer(9)), RunMembership::Announcement::kCandidate);
  EXPECT_EQ(m.bundleSeen(3, 0, peer(9)), RunMembership::Fate::kStranger);
  EXPECT_EQ(m.bundleSeen(0, 0, peer(1)), RunMembership::Fate::kHosted);
  EXPECT_EQ(m.bundleSeen(1, 0, peer(2)), RunMembership::Fate::kHosted);
  m.peerGone(peer(3), 0.0);
  const StepActions a = m.poll(0.1, false);
  ASSERT_EQ(a.rejoined.size(), 1u);
  ASSERT_EQ(a.fills.size(), 1u);
  EXPECT_EQ(a.fills[0].first, 3);
  EXPECT_EQ(a.fills[0].kind, Kind::kStranger);
  EXPECT_TRUE(a.complete);
}

// A bundle of the step already in from the old host has been delivered to the others and
// stands: the newcomer takes the block without a fill.
TEST(MembershipRun, RestartKeepsTheOldHostsBundleOfTheStep) {
  RunMembership m = threeBlocks();
  m.beginStep(6, 0.0);
  EXPECT_EQ(m.announce({3, 1, "r1", 99}, peer(9)), RunMembership::Announcement::kCandidate);
  allSend(m, 6);
  m.peerGone(peer(3), 0.0);
  const StepActions a = m.poll(0.1, false);
  ASSERT_EQ(a.rejoined.size(), 1u);
  EXPECT_TRUE(a.fills.empty());
  EXPECT_TRUE(a.complete);
}

// With losses tolerated, a lost block comes back whenever its process returns.
TEST(MembershipRun, LostBlockRejoinsWhenItsProcessReturns) {
  RunMembership m = threeBlocks(true);
  m.beginStep(8, 0.0);
  EXPECT_EQ(m.bundleSeen(0, 8, peer(1)), RunMembership::Fate::kHosted);
  EXPECT_EQ(m.bundleSeen(1, 8, peer(2)), RunMembership::Fate::kHosted);
  m.peerGone(peer(3), 0.0);
  EXPECT_EQ(m.poll(2.0, false).lostNow, (std::vector<std::int32_t>{3}));
  m.beginStep(9, 3.0);
  EXPECT_EQ(m.announce({3, 1, "r1", 77}, peer(7)), RunMembership::Announcement::kCandidate);
  EXPECT_EQ(m.bundleSeen(0, 9, peer(1)), RunMembership::Fate::kHosted);
  EXPECT_EQ(m.bundleSeen(1, 9, peer(2)), RunMembership::Fate::kHosted);
  const StepActions a = m.poll(3.0, false);
  ASSERT_EQ(a.rejoined.size(), 1u);
  ASSERT_EQ(a.fills.size(), 1u);  // one ghost: for the rejoined block, not a second as lost
  EXPECT_EQ(a.fills[0].kind, Kind::kGhost);
  EXPECT_TRUE(a.complete);
  EXPECT_TRUE(m.lost().empty());
  EXPECT_FALSE(m.blocks()[2].lost);
  EXPECT_FALSE(m.onlyLostRemain({true, true, true, false}));
}

}  // namespace
}  // namespace corca::membership
