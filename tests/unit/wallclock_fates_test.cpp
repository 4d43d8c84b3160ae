// The pure half of the wall-clock fault transport (common/faults/datagram_fates.h): per-link
// fates keyed by a message counter, and the queue of delayed copies.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "common/faults/datagram_fates.h"
#include "common/faults/fault_parse.h"

namespace corca::faults {
namespace {

DatagramFates fates(const char* spec) {
  return DatagramFates(parseFaultSpec(spec));
}

TEST(DatagramFates, TheNthDatagramOfALinkDrawsTheModelsFateOfStepN) {
  const char* spec = "seed=3,latency=100ms,jitter=40ms,loss=10%,burst=2%/30%,dup=5%";
  DatagramFates d = fates(spec);
  FaultModel model(parseFaultSpec(spec));
  for (std::int64_t n = 0; n < 300; ++n) {
    // Another link in between changes nothing on this one.
    d.next(5, 1, 0.0);
    const Fate got = d.next(2, 1, 0.0);
    const Fate want = model.fate(2, 1, n, 0.0);
    ASSERT_EQ(got.copies, want.copies) << n;
    for (int c = 0; c < got.copies; ++c)
      EXPECT_EQ(got.delayS[static_cast<std::size_t>(c)], want.delayS[static_cast<std::size_t>(c)]);
  }
  EXPECT_EQ(d.count(2, 1), 300);
  EXPECT_EQ(d.count(5, 1), 300);
  EXPECT_EQ(d.count(1, 2), 0);
}

TEST(DatagramFates, TheTallyCountsLossDuplicatesAndDelay) {
  DatagramFates d = fates("latency=100ms,loss=10%");
  for (int n = 0; n < 5000; ++n) d.next(0, 1, 0.0);
  const FaultTally& t = d.tally();
  EXPECT_EQ(t.datagrams, 5000);
  EXPECT_NEAR(t.lossRate(), 0.10, 0.015);
  EXPECT_EQ(t.duplicated, 0);
  EXPECT_EQ(t.copies, t.datagrams - t.lost);
  EXPECT_NEAR(t.meanDelayS(), 0.1, 1e-12);
  DatagramFates twice = fates("dup=100%");
  twice.next(0, 1, 0.0);
  EXPECT_EQ(twice.tally().duplicated, 1);
  EXPECT_EQ(twice.tally().copies, 2);
}

TEST(DatagramFates, APartitionCutsByRunTime) {
  DatagramFates d = fates("partition=10s-20s/0");
  EXPECT_FALSE(d.next(0, 1, 9.99).lost());
  EXPECT_TRUE(d.next(0, 1, 10.0).lost());
  EXPECT_TRUE(d.next(1, 0, 19.9).lost());
  EXPECT_FALSE(d.next(1, 2, 15.0).lost());  // both on the same side
  EXPECT_FALSE(d.next(0, 1, 20.0).lost());
}

TEST(DatagramFates, APerLinkKeyActsOnThatDirectedLinkOnly) {
  DatagramFates d = fates("2>7:loss=100%");
  EXPECT_TRUE(d.next(2, 7, 0.0).lost());
  EXPECT_FALSE(d.next(7, 2, 0.0).lost());
  EXPECT_FALSE(d.next(3, 7, 0.0).lost());
}

TEST(DueQueue, HandsOutByDueTimeThenByArrival) {
  DueQueue<std::string> q;
  EXPECT_FALSE(q.nextDue());
  q.push(0.30, "c");
  q.push(0.10, "a");
  q.push(0.30, "d");  // same time as c: after it
  q.push(0.20, "b");
  EXPECT_EQ(*q.nextDue(), 0.10);
  std::vector<std::string> out;
  q.take(0.05, out);
  EXPECT_TRUE(out.empty());
  q.take(0.20, out);
  EXPECT_EQ(out, (std::vector<std::string>{"a", "b"}));
  q.take(1.0, out);
  EXPECT_EQ(out, (std::vector<std::string>{"a", "b", "c", "d"}));
  EXPECT_EQ(q.size(), 0U);
}

TEST(DueQueue, DropsWhatAClosedChannelWaitsFor) {
  DueQueue<int> q;
  for (int i = 0; i < 10; ++i) q.push(0.1 * i, i);
  EXPECT_EQ(q.dropIf([](int i) { return i % 2 == 1; }), 5U);
  std::vector<int> out;
  q.take(10.0, out);
  EXPECT_EQ(out, (std::vector<int>{0, 2, 4, 6, 8}));
}

}  // namespace
}  // namespace corca::faults
