// common/intake/sample_gate.h: what an incoming neighbour state must satisfy to be used.
#include "common/intake/sample_gate.h"

#include <gtest/gtest.h>

#include <limits>

namespace corca::intake {
namespace {

constexpr double kDt = 0.1;

AgentState at(std::int32_t id, double x, double y) {
  AgentState s;
  s.id = id;
  s.position = Vec2(x, y);
  return s;
}

SampleGate gate() {
  return SampleGate(GateBounds{10.0, 8.0, 1.0, 1e-6}, 4);
}

TEST(SampleGate, AStateThatMovesAtMostItsSpeedIsAccepted) {
  SampleGate g = gate();
  const SenderBlock block{0, 2};
  EXPECT_EQ(g.admit(at(1, 2.0, 2.0), 0.0, block).admission, Admission::kAccepted);
  EXPECT_EQ(g.admit(at(1, 2.1, 2.0), kDt, block).admission, Admission::kAccepted);
  // Unheard for five steps: five steps' worth of travel.
  EXPECT_EQ(g.admit(at(1, 2.6, 2.0), 6 * kDt, block).admission, Admission::kAccepted);
  EXPECT_EQ(g.rejected(), 0);
  EXPECT_EQ(g.stale(), 0);
}

TEST(SampleGate, AnAgentOutsideTheSendersBlockIsRejectedAndNamed) {
  SampleGate g = gate();
  const GateAnswer a = g.admit(at(3, 2.0, 2.0), 0.0, SenderBlock{0, 2});
  EXPECT_EQ(a.admission, Admission::kRejected);
  EXPECT_EQ(a.reason, "agent 3 is not one of agents 0-1 it came from");
  EXPECT_TRUE(a.firstFromSender);
  // The fleet has four agents: an id past them is refused too.
  EXPECT_EQ(g.admit(at(7, 2.0, 2.0), 0.0, SenderBlock{7, 1}).admission, Admission::kRejected);
}

TEST(SampleGate, NonFiniteFieldsAndPositionsOffTheMapAreRejected) {
  SampleGate g = gate();
  const SenderBlock block{0, 4};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  AgentState s = at(0, 2.0, 2.0);
  s.velocity = Vec2(nan, 0.0);
  EXPECT_EQ(g.admit(s, 0.0, block).admission, Admission::kRejected);
  s = at(0, 2.0, 2.0);
  s.waypoint = Vec2(std::numeric_limits<double>::infinity(), 0.0);
  EXPECT_EQ(g.admit(s, 0.0, block).admission, Admission::kRejected);
  EXPECT_EQ(g.admit(at(0, 2.0, 2.0), nan, block).admission, Admission::kRejected);
  EXPECT_EQ(g.admit(at(1, -0.5, 2.0), 0.0, block).reason, "agent 1: position off the map");
  EXPECT_EQ(g.admit(at(1, 2.0, 8.5), 0.0, block).admission, Admission::kRejected);
  EXPECT_EQ(g.rejected(), 5);
}

TEST(SampleGate, OnlyTheFirstRejectionOfEachSenderIsToBeLogged) {
  SampleGate g = gate();
  EXPECT_TRUE(g.admit(at(0, -1.0, 0.0), 0.0, SenderBlock{0, 2}).firstFromSender);
  EXPECT_FALSE(g.admit(at(1, -1.0, 0.0), 0.0, SenderBlock{0, 2}).firstFromSender);
  EXPECT_TRUE(g.admit(at(2, -1.0, 0.0), 0.0, SenderBlock{2, 2}).firstFromSender);
  EXPECT_EQ(g.rejected(), 3);
}

TEST(SampleGate, AStateNoNewerThanTheNewestIsStaleNotHostile) {
  SampleGate g = gate();
  const SenderBlock block{0, 1};
  EXPECT_EQ(g.admit(at(0, 2.0, 2.0), 5 * kDt, block).admission, Admission::kAccepted);
  const GateAnswer old = g.admit(at(0, 1.9, 2.0), 4 * kDt, block);
  EXPECT_EQ(old.admission, Admission::kStale);
  EXPECT_FALSE(old.firstFromSender);
  EXPECT_EQ(g.admit(at(0, 2.0, 2.0), 5 * kDt, block).admission, Admission::kStale);
  EXPECT_EQ(g.stale(), 2);
  EXPECT_EQ(g.rejected(), 0);
}

TEST(SampleGate, ATeleportIsRejectedUntilTenConsistentStatesReanchorTheAgent) {
  SampleGate g = gate();
  const SenderBlock block{0, 1};
  ASSERT_EQ(g.admit(at(0, 2.0, 2.0), 0.0, block).admission, Admission::kAccepted);
  // 5 m away one step later: no robot at 1 m/s gets there.
  for (int k = 1; k < SampleGate::kReanchorSamples; ++k)
    EXPECT_EQ(g.admit(at(0, 7.0, 2.0), k * kDt, block).admission, Admission::kRejected) << k;
  EXPECT_EQ(g.admit(at(0, 7.0, 2.0), SampleGate::kReanchorSamples * kDt, block).admission,
            Admission::kAccepted);
  EXPECT_EQ(g.rejected(), SampleGate::kReanchorSamples - 1);
  // Anchored there: the next step's state is judged from the new place.
  EXPECT_EQ(g.admit(at(0, 7.05, 2.0), (SampleGate::kReanchorSamples + 1) * kDt, block).admission,
            Admission::kAccepted);
}

TEST(SampleGate, JumpsThatDisagreeWithEachOtherNeverReanchor) {
  SampleGate g = gate();
  const SenderBlock block{0, 1};
  ASSERT_EQ(g.admit(at(0, 2.0, 2.0), 0.0, block).admission, Admission::kAccepted);
  for (int k = 1; k <= 3 * SampleGate::kReanchorSamples; ++k) {
    const double x = k % 2 == 0 ? 7.0 : 9.0;  // alternating between two far places
    EXPECT_EQ(g.admit(at(0, x, 6.0), k * kDt, block).admission, Admission::kRejected) << k;
  }
}

}  // namespace
}  // namespace corca::intake
