// The in-step network (issue 22 item 2): the delay line's delivery steps, loss, duplicates,
// reordering and partitions, keyed so that the order of questions does not matter; and the
// local bus under faults (faulty_delivery.h): aged states, tokens of the newest packet, and the
// same deliveries whatever order receivers ask in.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "common/engine/faulty_delivery.h"
#include "common/engine/local_bus.h"
#include "common/faults/delay_line.h"
#include "common/faults/fault_parse.h"

namespace corca {
namespace {

using faults::DelayLine;
using faults::Fate;
using faults::FaultModel;
using faults::parseFaultSpec;

constexpr double kDt = 0.1;

Fate delayedBy(double a, double b = -1.0) {
  Fate f;
  f.copies = b < 0.0 ? 1 : 2;
  f.delayS = {a, b < 0.0 ? 0.0 : b};
  return f;
}

std::vector<int> taken(DelayLine<int>& line, std::int32_t receiver, std::int64_t step) {
  std::vector<DelayLine<int>::Arrival> out;
  line.take(receiver, step, out);
  std::vector<int> messages;
  for (const auto& a : out) messages.push_back(a.message);
  return messages;
}

TEST(DelayLine, DeliversAtTheFaultModelsStepAndOnlyThere) {
  DelayLine<int> line(kDt);
  line.send(1, 2, 5, delayedBy(0.0), 50);  // the fault-free bus: step 6
  line.send(1, 2, 6, delayedBy(0.2), 60);  // 200 ms: step 9
  line.send(1, 3, 6, delayedBy(0.3), 61);  // another receiver: step 10
  EXPECT_TRUE(taken(line, 2, 5).empty());
  EXPECT_EQ(taken(line, 2, 6), std::vector<int>{50});
  EXPECT_TRUE(taken(line, 2, 8).empty());
  EXPECT_EQ(taken(line, 2, 9), std::vector<int>{60});
  EXPECT_TRUE(taken(line, 2, 20).empty());  // taken once
  EXPECT_TRUE(taken(line, 3, 9).empty());
  EXPECT_EQ(taken(line, 3, 10), std::vector<int>{61});
}

TEST(DelayLine, ALostMessageNeverArrives) {
  DelayLine<int> line(kDt);
  Fate lost;
  lost.copies = 0;
  line.send(1, 2, 5, lost, 50);
  EXPECT_EQ(line.pending(2), 0u);
  EXPECT_TRUE(taken(line, 2, 1000).empty());
}

TEST(DelayLine, ADuplicateArrivesTwiceEachCopyAtItsOwnStep) {
  DelayLine<int> line(kDt);
  line.send(1, 2, 5, delayedBy(0.0, 0.25), 50);
  std::vector<DelayLine<int>::Arrival> out;
  line.take(2, 6, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].copy, 0);
  out.clear();
  line.take(2, 8, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].copy, 1);
  EXPECT_EQ(out[0].deliveryStep, 8);
  EXPECT_EQ(out[0].message, 50);
}

TEST(DelayLine, AHeldBackMessageArrivesAfterALaterOne) {
  DelayLine<int> line(kDt);
  line.send(1, 2, 5, delayedBy(0.3), 50);  // step 9
  line.send(1, 2, 6, delayedBy(0.0), 60);  // step 7
  EXPECT_EQ(taken(line, 2, 7), std::vector<int>{60});
  EXPECT_EQ(taken(line, 2, 9), std::vector<int>{50});
}

TEST(DelayLine, TheOrderOfSendsDoesNotChangeWhatArrives) {
  DelayLine<int> a(kDt), b(kDt);
  struct Sent {
    std::int32_t sender;
    std::int64_t step;
    double delay;
    int message;
  };
  const std::vector<Sent> sends = {
      {3, 4, 0.1, 34}, {1, 5, 0.0, 15}, {2, 4, 0.2, 24}, {1, 4, 0.2, 14}, {2, 5, 0.0, 25}};
  for (const Sent& s : sends) a.send(s.sender, 0, s.step, delayedBy(s.delay), s.message);
  for (auto s = sends.rbegin(); s != sends.rend(); ++s)
    b.send(s->sender, 0, s->step, delayedBy(s->delay), s->message);
  // By delivery step, then sender, then sent step.
  const std::vector<int> expected = {15, 25, 34, 14, 24};
  EXPECT_EQ(taken(a, 0, 7), expected);
  EXPECT_EQ(taken(b, 0, 7), expected);
}

TEST(DelayLine, APartitionCutsBothWaysDuringItsIntervalOnly) {
  FaultModel m(parseFaultSpec("partition=1s-2s/0-4"));
  DelayLine<int> line(kDt);
  for (std::int64_t k = 0; k < 30; ++k) {
    const double t = static_cast<double>(k) * kDt;
    line.send(2, 7, k, m.fate(2, 7, k, t), static_cast<int>(k));
    line.send(7, 2, k, m.fate(7, 2, k, t), static_cast<int>(k));
    line.send(1, 2, k, m.fate(1, 2, k, t), 100 + static_cast<int>(k));  // same side
  }
  std::vector<int> across, within;
  for (std::int64_t k = 0; k <= 31; ++k) {
    for (int v : taken(line, 7, k)) across.push_back(v);
    for (int v : taken(line, 2, k)) (v >= 100 ? within : across).push_back(v);
  }
  EXPECT_EQ(within.size(), 30u);
  EXPECT_EQ(across.size(), 2u * 20u);  // steps 10 to 19 (1.0 s to 1.9 s) cut, both ways
  for (int v : across) EXPECT_TRUE(v < 10 || v >= 20) << v;
}

// -- The bus under faults ------------------------------------------------------------------

AgentState stateOf(std::int32_t id, std::int64_t step, Vec2 position, Vec2 velocity) {
  AgentState s;
  s.id = id;
  s.step = step;
  s.position = position;
  s.velocity = velocity;
  return s;
}

// Agent 0 at the origin hears agent 1 moving at 0.5 m/s along x; published for step k.
void publishStep(LocalBus& bus, std::int64_t k, std::optional<CorridorToken> token = {}) {
  bus.publish(stateOf(0, k, Vec2::Zero(), Vec2::Zero()));
  bus.publish(stateOf(1, k, Vec2(1.0 + 0.05 * static_cast<double>(k), 0.0), Vec2(0.5, 0.0)));
  if (token) bus.publish(*token);
  bus.advance();
}

TEST(FaultyBus, ALateStateIsUsedAgedAStateOnTimeExactly) {
  LocalBus bus(50.0, 50.0, 3.0);
  bus.setFaults(parseFaultSpec("latency=200ms"), kDt, 1.0);
  std::vector<const AgentState*> seen;
  for (std::int64_t k = 0; k <= 2; ++k) {
    publishStep(bus, k);
    bus.deliver(Vec2::Zero(), 0, seen);
    if (k < 2) {
      EXPECT_TRUE(seen.empty()) << "step " << k;  // nothing has arrived yet
    }
  }
  // At step 2 the state of step 0 (sent in step -1, 200 ms late): 0.2 s old, standing still.
  ASSERT_EQ(seen.size(), 1u);
  EXPECT_EQ(seen[0]->step, 0);
  EXPECT_EQ(seen[0]->position, Vec2(1.0, 0.0));
  EXPECT_EQ(seen[0]->velocity, Vec2::Zero());
  EXPECT_NEAR(seen[0]->uncertainty, 0.2, 1e-12);

  LocalBus fresh(50.0, 50.0, 3.0);
  fresh.setFaults(parseFaultSpec("loss=0%,dup=0%,2>3:loss=100%"), kDt, 1.0);  // 0 -> 1 unfaulted
  publishStep(fresh, 0);
  fresh.deliver(Vec2::Zero(), 0, seen);
  ASSERT_EQ(seen.size(), 1u);
  EXPECT_EQ(seen[0]->velocity, Vec2(0.5, 0.0));
  EXPECT_EQ(seen[0]->uncertainty, 0.0);
}

TEST(FaultyBus, ACutOffNeighbourIsADiscGrowingAtMaxSpeedNeverForgotten) {
  LocalBus bus(50.0, 50.0, 3.0);
  bus.setFaults(parseFaultSpec("partition=0.25s-100s/1"), kDt, 1.0);
  std::vector<const AgentState*> seen;
  for (std::int64_t k = 0; k <= 40; ++k) {
    publishStep(bus, k);
    bus.deliver(Vec2::Zero(), 0, seen);
  }
  // States for steps up to 3 were sent before 0.25 s (in steps -1 to 2, at -0.1 s to 0.2 s);
  // then nothing for 37 steps.
  ASSERT_EQ(seen.size(), 1u);
  EXPECT_EQ(seen[0]->step, 3);
  EXPECT_EQ(seen[0]->position, Vec2(1.15, 0.0));
  EXPECT_EQ(seen[0]->velocity, Vec2::Zero());
  EXPECT_NEAR(seen[0]->uncertainty, 3.7, 1e-9);
}

CorridorToken tokenOf(std::int32_t agent, std::int64_t claimStep) {
  CorridorToken t;
  t.agent = agent;
  t.corridor = 4;
  t.claimStep = claimStep;
  return t;
}

TEST(FaultyBus, TokensArriveLateAndAbsenceIsRelease) {
  LocalBus bus(50.0, 50.0, 3.0);
  bus.setFaults(parseFaultSpec("1>0:latency=300ms"), kDt, 1.0);
  const FaultyDelivery& faulty = *bus.faults();
  std::vector<const AgentState*> seen;
  for (std::int64_t k = 0; k <= 7; ++k) {
    publishStep(bus, k, k <= 3 ? std::optional(tokenOf(1, k)) : std::nullopt);
    bus.deliver(Vec2::Zero(), 0, seen);
    const std::vector<CorridorToken> tokens = faulty.tokens(0, 4);
    if (k < 3 || k == 7) {
      EXPECT_TRUE(tokens.empty()) << "step " << k;  // not yet arrived; released at step 4
    } else {
      ASSERT_EQ(tokens.size(), 1u) << "step " << k;
      EXPECT_EQ(tokens[0].claimStep, k - 3);  // three steps late
    }
  }
}

// Under jitter packets overtake each other; a receiver keeps the token of the newest it heard
// (the one whose state it keeps), never one an older packet brings in late.
TEST(FaultyBus, AnOlderPacketArrivingLateChangesNoToken) {
  LocalBus bus(50.0, 50.0, 100.0);  // agent 1 stays in range
  bus.setFaults(parseFaultSpec("seed=11,jitter=500ms"), kDt, 1.0);
  const FaultyDelivery& faulty = *bus.faults();
  std::vector<const AgentState*> seen;
  int checked = 0;
  for (std::int64_t k = 0; k <= 200; ++k) {
    const bool holds = (k / 10) % 2 == 0;  // holds for ten steps, then none for ten
    publishStep(bus, k, holds ? std::optional(tokenOf(1, k)) : std::nullopt);
    bus.deliver(Vec2::Zero(), 0, seen);
    if (seen.empty()) continue;
    const std::int64_t newest = seen[0]->step;
    const std::vector<CorridorToken> tokens = faulty.tokens(0, 4);
    if ((newest / 10) % 2 == 0) {
      ASSERT_EQ(tokens.size(), 1u) << "step " << k;
      EXPECT_EQ(tokens[0].claimStep, newest) << "step " << k;
    } else {
      EXPECT_TRUE(tokens.empty()) << "step " << k;
    }
    ++checked;
  }
  EXPECT_GT(checked, 150);
}

// Several receivers asking in different orders, over many steps of a lossy, jittery, bursty,
// duplicating and reordering network, hear exactly the same.
TEST(FaultyBus, TheOrderReceiversAskInDoesNotMatter) {
  const auto spec = parseFaultSpec(
      "seed=5,latency=50ms,jitter=150ms,loss=20%,burst=10%/30%,dup=10%,"
      "reorder=10%/200ms,partition=1s-2s/0+2");
  LocalBus a(50.0, 50.0, 3.0), b(50.0, 50.0, 3.0);
  a.setFaults(spec, kDt, 1.0);
  b.setFaults(spec, kDt, 1.0);
  std::vector<const AgentState*> seenA, seenB;
  for (std::int64_t k = 0; k < 60; ++k) {
    for (LocalBus* bus : {&a, &b}) {
      for (std::int32_t id = 0; id < 4; ++id)
        bus->publish(stateOf(id, k, Vec2(0.1 * static_cast<double>(id * k % 7), 0.3 * id),
                             Vec2(0.1 * id, 0.0)));
      bus->advance();
    }
    for (std::int32_t id = 0; id < 4; ++id) {
      const std::int32_t other = 3 - id;
      a.deliver(Vec2::Zero(), id, seenA);
      b.deliver(Vec2::Zero(), other, seenB);
      std::vector<AgentState> gotA, gotB;
      for (const AgentState* s : seenA) gotA.push_back(*s);
      b.deliver(Vec2::Zero(), id, seenB);  // asked again: the same answer
      for (const AgentState* s : seenB) gotB.push_back(*s);
      ASSERT_EQ(gotA.size(), gotB.size()) << "step " << k << " agent " << id;
      for (std::size_t n = 0; n < gotA.size(); ++n) {
        EXPECT_EQ(gotA[n].id, gotB[n].id);
        EXPECT_EQ(gotA[n].step, gotB[n].step);
        EXPECT_EQ(gotA[n].uncertainty, gotB[n].uncertainty);
      }
    }
  }
}

}  // namespace
}  // namespace corca
