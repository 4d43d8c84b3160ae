// The corridor tracker driving the delay-proof handshake (corridor_tracker.h, useHandshakes;
// docs/corridor-tokens.md, "How the tracker drives the handshake"): two agents meeting head-on at
// a one-cell door, one waits while the other passes, and never are both granted or inside in
// opposite directions, whatever the delay and loss of their tokens. The same harness run with the
// step rule under delay finds a breach, so the check can fail.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>

#include "common/policy/corridor_tracker.h"
#include "tests/unit/test_grids.h"

namespace corca {
namespace {

// The door between two rooms, crossed along the middle row by agent 0 from the left and agent 1
// from the right.
struct HeadOn {
  HeadOn() : world(test::twoRoomsWithADoor(), Params{}) {
    for (int x = 1; x <= 7; ++x) plans[0].guidance.push_back(Cell{x, 3});
    for (int x = 7; x >= 1; --x) plans[1].guidance.push_back(Cell{x, 3});
    groups.resize(world.corridors.corridors().size());
    for (int a = 0; a < 2; ++a) {
      plans[a].traversals = corridorTraversals(world.corridors, plans[a].guidance);
      const Traversal& t = plans[a].traversals.at(0);
      groups[static_cast<std::size_t>(t.corridor)][t.direction].push_back(a);
    }
  }
  int door() const { return world.corridors.corridorAt(Cell{4, 3}); }

  StaticWorld world;
  AgentPlan plans[2];
  std::vector<std::array<std::vector<int>, 2>> groups;
};

struct HandshakeOutcome {
  bool breach = false;         // both granted or inside, opposite directions (the handshake)
  bool bothInTheDoor = false;  // both standing in the door cell at once
  bool bothThrough = false;
  std::int64_t firstThrough = -1;  // the agent that reached its far end first
  std::int64_t steps = 0;
};

// Runs the pair: tokens of step k arrive at k + 1 + delay (uniform in [0, maxDelay]), each lost
// with probability `loss` while step < healAt; from then on every token arrives at the next step.
HandshakeOutcome runTracker(bool handshake, int maxDelay, double loss, std::uint32_t seed,
                            std::int64_t healAt) {
  HeadOn f;
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> delay(0, maxDelay);
  std::bernoulli_distribution lost(loss);
  CorridorTracker trackers[2] = {CorridorTracker(0, f.plans[0]), CorridorTracker(1, f.plans[1])};
  if (handshake)
    for (std::int32_t a = 0; a < 2; ++a) trackers[a].useHandshakes(AgentHandshakes(a, f.groups));
  // Each starts two cells before the door, x = 2 and x = 6, and walks at full speed (a tenth of a
  // cell per step) unless told to wait: `walked` metres along its guidance path.
  double walked[2] = {1.0, 1.0};
  const auto positionOf = [&](std::int32_t a) -> Vec2 {
    Vec2 p = f.world.grid.centre(f.plans[a].guidance.front());
    p.x() += a == 0 ? walked[a] : -walked[a];
    return p;
  };
  const double length = static_cast<double>(f.plans[0].guidance.size() - 1);
  const auto cellOf = [&](std::int32_t a) { return f.world.grid.cellAt(positionOf(a)); };
  std::multimap<std::int64_t, HandshakeToken> handshakesInFlight;
  std::multimap<std::int64_t, CorridorToken> tokensInFlight;
  HandshakeOutcome out;
  constexpr std::int64_t kSteps = 3000;
  for (std::int64_t step = 0; step < kSteps; ++step) {
    std::vector<CorridorToken> delivered;
    for (auto it = tokensInFlight.begin(); it != tokensInFlight.end() && it->first <= step;)
      delivered.push_back(it->second), it = tokensInFlight.erase(it);
    std::vector<HandshakeToken> arrived;
    for (auto it = handshakesInFlight.begin(); it != handshakesInFlight.end() && it->first <= step;)
      arrived.push_back(it->second), it = handshakesInFlight.erase(it);
    const ClaimDigest digest(delivered, f.door());
    struct Verdicts : ClaimVerdicts {
      Verdicts(const ClaimDigest& d, const std::vector<CorridorToken>& t) : digest(d), tokens(t) {}
      Grant evaluate(const CorridorToken& mine, std::int64_t s, std::int64_t l) const override {
        return digest.evaluate(mine, s, l);
      }
      std::optional<std::int8_t> clearingEnd(const CorridorToken& parked) const override {
        return corca::clearingEnd(parked, tokens);
      }
      const ClaimDigest& digest;
      const std::vector<CorridorToken>& tokens;
    } verdicts(digest, delivered);
    const auto sendAt = [&] { return step < healAt ? step + 1 + delay(rng) : step + 1; };
    const auto drop = [&] { return step < healAt && lost(rng); };
    for (std::int32_t a = 0; a < 2; ++a) {
      if (AgentHandshakes* h = trackers[a].handshakes())
        for (const HandshakeToken& t : arrived)
          if (t.agent != a) h->receive(t);
      const Vec2 position = positionOf(a);
      const bool parked = walked[a] >= length - 1e-9;
      const auto o = trackers[a].update(f.world, step, position, parked, &verdicts, {});
      if (o.token && !drop()) tokensInFlight.emplace(sendAt(), *o.token);
      if (AgentHandshakes* h = trackers[a].handshakes())
        for (const HandshakeToken& t : h->publish())
          if (!drop()) handshakesInFlight.emplace(sendAt(), t);
      if (!o.wait && !parked) walked[a] = std::min(length, walked[a] + 0.1);
      if (walked[a] >= length - 1e-9 && out.firstThrough < 0) out.firstThrough = a;
    }
    // Granted or inside, by what each tracker publishes as its corridor token's state, and by
    // its handshake where it has one.
    int holding = 0;
    for (std::int32_t a = 0; a < 2; ++a) {
      if (const AgentHandshakes* h = trackers[a].handshakes()) {
        const HandshakeStatus s = h->of(f.door())->status();
        if (s == HandshakeStatus::kGranted || s == HandshakeStatus::kInside) ++holding;
      } else if (trackers[a].awaitingEntry() ||
                 f.world.corridors.corridorAt(cellOf(a)) == f.door()) {
        ++holding;
      }
    }
    out.breach = out.breach || holding == 2;
    const bool in0 = cellOf(0) == Cell{4, 3};
    const bool in1 = cellOf(1) == Cell{4, 3};
    out.bothInTheDoor = out.bothInTheDoor || (in0 && in1);
    out.steps = step;
    if (walked[0] >= length - 1e-9 && walked[1] >= length - 1e-9) {
      out.bothThrough = true;
      break;
    }
  }
  return out;
}

TEST(CorridorTrackerHandshake, HeadOnAtADoorOneWaitsWhileTheOtherPasses) {
  const HandshakeOutcome o = runTracker(true, 0, 0.0, 1, 0);
  EXPECT_FALSE(o.breach);
  EXPECT_FALSE(o.bothInTheDoor);
  EXPECT_TRUE(o.bothThrough) << "after " << o.steps << " steps";
  // Both claim in the same step, dated alike: the lower id goes first.
  EXPECT_EQ(o.firstThrough, 0);
}

TEST(CorridorTrackerHandshake, NeverBothDirectionsUnderDelayAndLossAndBothPassOnceItHeals) {
  for (std::uint32_t seed = 1; seed <= 300; ++seed) {
    const int maxDelay = static_cast<int>(seed % 9);
    const double loss = 0.1 * static_cast<double>(seed % 6);
    const HandshakeOutcome o = runTracker(true, maxDelay, loss, seed, 200);
    ASSERT_FALSE(o.breach) << "seed " << seed;
    ASSERT_FALSE(o.bothInTheDoor) << "seed " << seed;
    ASSERT_TRUE(o.bothThrough) << "seed " << seed << " after " << o.steps << " steps";
  }
}

// The harness can see a breach: the step rule, which needs every token seen at the next step,
// grants both when their claims arrive late.
TEST(CorridorTrackerHandshake, TheStepRuleUnderDelayBreaksWhatTheHarnessChecks) {
  int breaches = 0;
  for (std::uint32_t seed = 1; seed <= 50; ++seed) {
    const HandshakeOutcome o = runTracker(false, 6, 0.0, seed, 1 << 20);
    if (o.breach && o.bothInTheDoor) ++breaches;
  }
  EXPECT_GT(breaches, 0);
  // Without delay the step rule is safe too.
  const HandshakeOutcome o = runTracker(false, 0, 0.0, 1, 0);
  EXPECT_FALSE(o.breach);
  EXPECT_TRUE(o.bothThrough);
}

}  // namespace
}  // namespace corca
