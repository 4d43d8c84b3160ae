// The wall-clock loop's pure parts (common/realtime): the drift-free schedule and its deadline
// accounting, the histograms a fleet's percentiles come from, and how neighbour states age.
#include <gtest/gtest.h>

#include "common/realtime/cycle_schedule.h"
#include "common/realtime/loop_stats.h"
#include "common/realtime/neighbour_memory.h"

namespace corca {
namespace {

TEST(CycleSchedule, StartsAreFixedByTheFirstAndThePeriod) {
  const CycleSchedule s(2.0, 0.1);
  EXPECT_DOUBLE_EQ(s.startOf(0), 2.0);
  EXPECT_DOUBLE_EQ(s.startOf(10), 3.0);
  // Before the start, and on time: the next cycle in order.
  EXPECT_EQ(s.next(-1, 1.0), 0);
  EXPECT_EQ(s.next(0, 2.05), 1);
  // A cycle that ran long: the starts it overran are skipped, the newest one runs.
  EXPECT_EQ(s.next(1, 2.43), 4);
}

TEST(LoopTimer, CountsSkippedCyclesAndLatePublicationsAsMisses) {
  const CycleSchedule s(0.0, 0.1);
  LoopTimer timer(s);
  timer.started(0, 0.001);
  timer.published(0, 0.01);
  timer.started(1, 0.1005);
  timer.published(1, 0.25);  // after cycle 2's start
  timer.started(3, 0.3);     // cycle 2 never ran
  timer.published(3, 0.31);
  EXPECT_EQ(timer.stats().cycles, 3);
  EXPECT_EQ(timer.stats().skipped, 1);
  EXPECT_EQ(timer.stats().deadlineMisses, 2);
  EXPECT_EQ(timer.stats().startLag.count(), 3U);
  EXPECT_NEAR(timer.stats().startLag.quantile(1.0), 0.0011, 1e-9);
}

TEST(DurationHistogram, QuantilesAreUpperBinEdgesAndAddUpAcrossProcesses) {
  DurationHistogram a, b;
  for (int i = 0; i < 99; ++i) a.add(0.00005);  // first bin
  b.add(0.0123);
  a.merge(b);
  EXPECT_EQ(a.count(), 100U);
  EXPECT_NEAR(a.quantile(0.5), 1e-4, 1e-12);
  EXPECT_NEAR(a.quantile(0.99), 1e-4, 1e-12);
  EXPECT_NEAR(a.quantile(1.0), 0.0124, 1e-12);
  // Beyond the range: the last bin, read as "at least".
  DurationHistogram c;
  c.add(5.0);
  c.add(-1.0);  // a clock that stepped back counts as no lag
  EXPECT_NEAR(c.quantile(1.0), 511 * 1e-4, 1e-12);
  EXPECT_NEAR(c.quantile(0.5), 1e-4, 1e-12);
  // Counts from elsewhere: bins past the end land in the last one.
  const std::uint32_t counts[600] = {};
  DurationHistogram d;
  d.addCounts(counts, 600);
  EXPECT_EQ(d.count(), 0U);
  EXPECT_EQ(d.quantile(0.5), 0.0);
}

AgentState neighbourState(std::int32_t id, Vec2 p, Vec2 v) {
  AgentState s;
  s.id = id;
  s.position = p;
  s.velocity = v;
  return s;
}

TEST(NeighbourMemory, AStateOfTheLastCycleIsExactAfterItsCommand) {
  NeighbourMemory m(AgingRule{0.1, 1.0, 0.0});
  m.hear(neighbourState(3, Vec2(1, 1), Vec2(1, 0)), 0.9, 1.0);
  const auto& view = m.view(1.0);
  ASSERT_EQ(view.size(), 1U);
  EXPECT_NEAR(view[0].position.x(), 1.1, 1e-12);
  EXPECT_NEAR(view[0].velocity.x(), 1.0, 1e-12);
  EXPECT_NEAR(view[0].uncertainty, 0.0, 1e-12);
  EXPECT_NEAR(m.ages()[0], 0.1, 1e-12);
}

TEST(NeighbourMemory, AnOlderStateStopsAndGrowsAtMaxSpeed) {
  NeighbourMemory m(AgingRule{0.1, 1.0, 0.02});
  m.hear(neighbourState(3, Vec2(1, 1), Vec2(1, 0)), 0.5, 0.6);
  const auto& view = m.view(1.0);  // 0.5 s old: 0.4 s beyond its command's cycle
  ASSERT_EQ(view.size(), 1U);
  EXPECT_NEAR(view[0].position.x(), 1.1, 1e-12);  // moved for one cycle only
  EXPECT_EQ(view[0].velocity, Vec2::Zero());
  EXPECT_NEAR(view[0].uncertainty, 0.4 + 0.02, 1e-12);
  // Silence never makes it disappear; it only grows.
  EXPECT_NEAR(m.view(11.0)[0].uncertainty, 10.4 + 0.02, 1e-9);
}

TEST(NeighbourMemory, KeepsTheNewestWhateverTheOrderOfArrival) {
  NeighbourMemory m(AgingRule{0.1, 1.0, 0.0});
  EXPECT_EQ(m.hear(neighbourState(1, Vec2(2, 0), Vec2::Zero()), 0.2, 0.3),
            NeighbourMemory::Heard::kKept);
  EXPECT_EQ(m.hear(neighbourState(1, Vec2(1, 0), Vec2::Zero()), 0.1, 0.3),
            NeighbourMemory::Heard::kOlder);
  EXPECT_EQ(m.hear(neighbourState(1, Vec2(1, 0), Vec2::Zero()), 0.2, 0.3),
            NeighbourMemory::Heard::kOlder);  // a duplicate
  EXPECT_NEAR(m.view(0.3)[0].position.x(), 2.0, 1e-12);
}

TEST(NeighbourMemory, APositionWithoutACommandGrowsFromItsOwnTime) {
  NeighbourMemory m(AgingRule{0.1, 2.0, 0.0});
  m.hear(neighbourState(1, Vec2(2, 0), Vec2(1, 0)), 1.0, 1.0, false);
  const auto& view = m.view(1.25);
  EXPECT_EQ(view[0].velocity, Vec2::Zero());
  EXPECT_NEAR(view[0].position.x(), 2.0, 1e-12);
  EXPECT_NEAR(view[0].uncertainty, 0.5, 1e-12);
}

TEST(NeighbourMemory, AClockAheadOfTheBoundIsTreatedAsStale) {
  NeighbourMemory m(AgingRule{0.1, 1.0, 0.05});
  EXPECT_EQ(m.hear(neighbourState(4, Vec2(0, 0), Vec2::Zero()), 1.04, 1.0),
            NeighbourMemory::Heard::kKept);  // within the skew bound
  EXPECT_EQ(m.hear(neighbourState(5, Vec2(0, 0), Vec2::Zero()), 1.55, 1.0),
            NeighbourMemory::Heard::kClockAhead);
  const auto& view = m.view(1.0);
  ASSERT_EQ(view.size(), 2U);
  EXPECT_NEAR(view[1].uncertainty, 0.5 + 0.05, 1e-9);  // grown by its offset beyond the bound
}

TEST(NeighbourMemory, AViewLeavesOutTheAgentsOfTheAskingBlock) {
  NeighbourMemory m(AgingRule{});
  for (std::int32_t id = 0; id < 5; ++id)
    m.hear(neighbourState(id, Vec2(id, 0), Vec2::Zero()), 0, 0);
  const auto& view = m.view(0.0, 1, 2);
  ASSERT_EQ(view.size(), 3U);
  EXPECT_EQ(view[0].id, 0);
  EXPECT_EQ(view[1].id, 3);
  EXPECT_EQ(view[2].id, 4);
}

// A lost robot has stopped: its disc stops growing at the verdict, and nothing heard of it
// later (a stale copy, or a process wrongly thought lost) moves it again.
TEST(NeighbourMemory, ALostNeighbourIsFrozenAtTheVerdict) {
  NeighbourMemory m(AgingRule{0.1, 1.0, 0.0});
  m.hear(neighbourState(2, Vec2(1, 1), Vec2(1, 0)), 0.5, 0.5);
  m.hear(neighbourState(4, Vec2(3, 3), Vec2(1, 0)), 0.5, 0.5);
  m.lose(2, 2.6);
  m.lose(7, 2.6);  // never heard of: nothing to freeze
  const auto& view = m.view(10.0);
  ASSERT_EQ(view.size(), 2U);
  EXPECT_NEAR(view[0].uncertainty, 2.0, 1e-12);  // 2.1 s old at the verdict, one cycle exact
  EXPECT_EQ(view[0].velocity, Vec2::Zero());
  EXPECT_NEAR(view[1].uncertainty, 9.4, 1e-12);  // the other one keeps growing
  EXPECT_EQ(m.hear(neighbourState(2, Vec2(5, 5), Vec2::Zero()), 9.0, 10.0),
            NeighbourMemory::Heard::kOlder);
  EXPECT_NEAR(m.view(20.0)[0].uncertainty, 2.0, 1e-12);
  EXPECT_NEAR(m.view(20.0)[0].position.x(), 1.1, 1e-12);
}

// A verdict that says where the robot stopped puts it there, with no growth at all, whether it
// was heard of before or not.
TEST(NeighbourMemory, ALostNeighbourStandsWhereTheVerdictSaysItStopped) {
  NeighbourMemory m(AgingRule{0.1, 1.0, 0.0});
  m.hear(neighbourState(2, Vec2(1, 1), Vec2(1, 0)), 0.5, 0.5);
  m.lose(2, 3.0, Vec2(1.7, 1.2));
  m.lose(5, 3.0, Vec2(4.0, 4.0));
  const auto& view = m.view(30.0);
  ASSERT_EQ(view.size(), 2U);
  EXPECT_EQ(view[0].position, Vec2(1.7, 1.2));
  EXPECT_EQ(view[0].velocity, Vec2::Zero());
  EXPECT_EQ(view[0].uncertainty, 0.0);
  EXPECT_EQ(view[1].id, 5);
  EXPECT_EQ(view[1].position, Vec2(4.0, 4.0));
  EXPECT_EQ(view[1].uncertainty, 0.0);
}

}  // namespace
}  // namespace corca
