// The delay-proof corridor handshake (common/protocol/token_handshake.h): its rules on hand-made
// exchanges, and a property test that runs it under 1500 random schedules of delay, loss,
// duplication and reordering, with members lost on the way, checking at every step that no two
// live members are granted or inside in opposite directions, and that once the network is perfect
// every claim is granted within the bound of docs/corridor-tokens.md ("Under delay").
#include "common/protocol/token_handshake.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <random>
#include <stdexcept>

#include "common/protocol/agent_handshakes.h"

namespace corca {
namespace {

// Every token of `from` delivered to every other handshake of the list, in order.
void exchange(std::vector<CorridorHandshake*> all) {
  std::vector<HandshakeToken> tokens;
  for (CorridorHandshake* h : all) tokens.push_back(h->publish());
  for (CorridorHandshake* h : all)
    for (const HandshakeToken& t : tokens) h->receive(t);
}

TEST(TokenHandshake, AloneInItsGroupItEntersAtOnce) {
  CorridorHandshake a(0, 3, {0});
  EXPECT_FALSE(a.tryEnter());  // no claim
  a.claim(0, 5);
  EXPECT_TRUE(a.tryEnter());
  EXPECT_EQ(a.status(), HandshakeStatus::kGranted);
}

TEST(TokenHandshake, EntryNeedsEveryMembersAcknowledgementOfThisVeryClaim) {
  CorridorHandshake a(0, 3, {0, 1});
  CorridorHandshake b(1, 3, {0, 1});
  a.claim(0, 5);
  EXPECT_FALSE(a.tryEnter());
  ASSERT_TRUE(a.blocker());
  EXPECT_EQ(a.blocker()->agent, 1);
  exchange({&a, &b});  // b sees the claim
  EXPECT_FALSE(a.tryEnter());
  exchange({&a, &b});  // a sees b's acknowledgement
  // Re-dated: a new claim, which b has not acknowledged yet.
  a.claim(0, 6);
  EXPECT_FALSE(a.tryEnter());
  exchange({&a, &b});
  exchange({&a, &b});
  EXPECT_TRUE(a.tryEnter());
}

TEST(TokenHandshake, OppositeClaimsTheEarlierGoesTheLaterWaitsForItsRelease) {
  CorridorHandshake a(0, 3, {0, 1});
  CorridorHandshake b(1, 3, {0, 1});
  a.claim(0, 7);
  b.claim(1, 4);  // earlier
  for (int k = 0; k < 3; ++k) exchange({&a, &b});
  EXPECT_TRUE(b.tryEnter());
  EXPECT_FALSE(a.tryEnter());
  b.entered();
  for (int k = 0; k < 3; ++k) exchange({&a, &b});
  EXPECT_FALSE(a.tryEnter());
  b.release();
  exchange({&a, &b});  // a sees the release, b acknowledges a (idle)
  exchange({&a, &b});
  EXPECT_TRUE(a.tryEnter());
}

TEST(TokenHandshake, MutualPromisesTheEarlierClaimPassesOverItsOwn) {
  CorridorHandshake a(0, 3, {0, 1});
  CorridorHandshake b(1, 3, {0, 1});
  b.claim(1, 9);
  exchange({&a, &b});
  exchange({&a, &b});  // a, idle, has promised b's claim
  a.claim(0, 2);       // then claims, earlier, the other way
  for (int k = 0; k < 3; ++k) exchange({&a, &b});
  // b acknowledges a's earlier claim: both are bound, a passes over its promise, b may not.
  EXPECT_FALSE(b.tryEnter());
  EXPECT_TRUE(a.tryEnter());
  EXPECT_FALSE(b.tryEnter());
}

TEST(TokenHandshake, StaleAndDuplicatedTokensChangeNothing) {
  CorridorHandshake a(0, 3, {0, 1});
  CorridorHandshake b(1, 3, {0, 1});
  a.claim(0, 5);
  exchange({&a, &b});
  const HandshakeToken acked = b.publish();
  b.claim(1, 1);  // b turns to an earlier opposite claim: its acknowledgement of a is kept
  const HandshakeToken later = b.publish();
  EXPECT_EQ(later.acks, acked.acks);
  a.receive(later);
  a.receive(acked);  // stale: ignored
  a.receive(acked);
  EXPECT_EQ(a.newestOf(1)->version, later.version);
}

TEST(TokenHandshake, ALostMemberHoldsNobodyBackAndIsNotHeardAgain) {
  CorridorHandshake a(0, 3, {0, 1, 2});
  CorridorHandshake b(1, 3, {0, 1, 2});
  CorridorHandshake c(2, 3, {0, 1, 2});
  c.claim(1, 1);
  for (int k = 0; k < 2; ++k) exchange({&a, &b, &c});
  ASSERT_TRUE(c.tryEnter());
  c.entered();
  const HandshakeToken last = c.publish();
  a.claim(0, 5);
  for (int k = 0; k < 3; ++k) exchange({&a, &b});  // c is gone
  EXPECT_FALSE(a.tryEnter());
  a.memberLost(2);
  a.receive(last);  // in flight from before the verdict
  EXPECT_EQ(a.newestOf(2), nullptr);
  EXPECT_TRUE(a.tryEnter());
}

TEST(TokenHandshake, AMemberThatLeftTheGroupIsNoLongerWaitedFor) {
  CorridorHandshake a(0, 3, {0, 1, 2});
  CorridorHandshake b(1, 3, {0, 1, 2});
  CorridorHandshake c(2, 3, {0, 1, 2});
  c.leave();
  EXPECT_THROW(c.claim(0, 1), std::logic_error);
  a.claim(0, 5);
  const HandshakeToken done = c.publish();
  EXPECT_EQ(done.status, HandshakeStatus::kDone);
  EXPECT_TRUE(done.acks.empty());
  for (int k = 0; k < 2; ++k) exchange({&a, &b});
  EXPECT_FALSE(a.tryEnter());  // c has not been heard
  a.receive(done);
  EXPECT_TRUE(a.tryEnter());
}

TEST(TokenHandshake, AHolderFromTheStartNeverAcknowledgesTheOtherWayUntilItLeaves) {
  CorridorHandshake a(0, 3, {0, 1});
  CorridorHandshake b(1, 3, {0, 1});
  a.startInside(0);
  b.claim(1, -1);  // also starts inside, behind: it claims instead
  for (int k = 0; k < 4; ++k) exchange({&a, &b});
  EXPECT_EQ(a.status(), HandshakeStatus::kInside);
  EXPECT_FALSE(b.tryEnter());
  a.release();
  exchange({&a, &b});
  exchange({&a, &b});
  EXPECT_TRUE(b.tryEnter());
}

TEST(TokenHandshake, MisuseIsRefused) {
  CorridorHandshake a(0, 3, {0});
  EXPECT_THROW(a.entered(), std::logic_error);
  a.claim(0, 1);
  ASSERT_TRUE(a.tryEnter());
  EXPECT_THROW(a.claim(1, 2), std::logic_error);
  EXPECT_THROW(CorridorHandshake(-1, 0, {}), std::invalid_argument);
}

TEST(TokenHandshake, AnAgentsHandshakesAreThoseOfItsPlansCorridorsAndRouteTokens) {
  // Corridor 0: agents 0 and 1; corridor 1: none; corridor 2: 1 and 2.
  const std::vector<std::array<std::vector<int>, 2>> groups = {
      {std::vector<int>{0}, std::vector<int>{1}}, {}, {std::vector<int>{1, 2}, {}}};
  AgentHandshakes zero(0, groups);
  AgentHandshakes one(1, groups);
  EXPECT_EQ(zero.corridors(), std::vector<std::int32_t>{0});
  EXPECT_EQ(one.corridors(), (std::vector<std::int32_t>{0, 2}));
  EXPECT_EQ(zero.of(2), nullptr);
  one.of(0)->claim(1, 3);
  for (int k = 0; k < 2; ++k) {
    for (const HandshakeToken& t : one.publish()) zero.receive(t);
    for (const HandshakeToken& t : zero.publish()) one.receive(t);
  }
  EXPECT_TRUE(one.of(0)->tryEnter());  // 0 acknowledged; 2 is not in corridor 0's group
  one.of(2)->claim(0, 4);
  EXPECT_FALSE(one.of(2)->tryEnter());
  one.memberLost(2);
  EXPECT_TRUE(one.of(2)->tryEnter());
}

// --- The property test --------------------------------------------------------------------

// One member of a random schedule: the passes it wants to make, and where it is.
struct Walker {
  struct Pass {
    std::int8_t direction;
    std::int64_t from;  // earliest step it claims
    int enterDelay;     // steps from its grant to inside
    int dwell;          // steps inside
  };
  std::vector<Pass> passes;
  std::size_t next = 0;
  std::int64_t grantedAt = -1;
  std::int64_t insideAt = -1;
  std::int64_t claimedAt = -1;  // the step its current claim was last made
  bool dead = false;
  bool done() const { return next >= passes.size(); }
};

struct Message {
  int to;
  std::size_t token;  // index in the schedule's published tokens
};

struct Outcome {
  bool safe = true;
  std::string breach;
  bool live = true;
  std::int64_t healedAt = 0;
  std::int64_t finishedAt = 0;
  std::int64_t bound = 0;
  std::int64_t longestWaitAfterHeal = 0;
  int oppositeWaits = 0;  // claims that waited for the other direction: the test has teeth
};

constexpr int kMaxEnterDelay = 3;
constexpr int kMaxDwell = 10;
constexpr int kMaxVerdictDelay = 20;
// Steps a claim may wait, once the network is perfect, for each claim ahead of it (docs: the
// holders ahead enter and leave, kMaxEnterDelay + kMaxDwell, and the release and the
// acknowledgements take a round trip each) and for itself.
constexpr int kStepsPerClaimAhead = kMaxEnterDelay + kMaxDwell + 5;

Outcome runSchedule(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const auto uniform = [&](std::int64_t lo, std::int64_t hi) {
    return std::uniform_int_distribution<std::int64_t>(lo, hi)(rng);
  };
  const auto chance = [&](double p) { return std::bernoulli_distribution(p)(rng); };

  const int n = static_cast<int>(uniform(2, 8));
  const std::int64_t heal = uniform(30, 150);
  const std::int64_t maxDelay = std::vector<std::int64_t>{0, 2, 8, 40}[uniform(0, 3)];
  const double loss = std::vector<double>{0.0, 0.2, 0.5, 0.9}[uniform(0, 3)];
  const double duplicate = chance(0.5) ? 0.5 : 0.0;
  const double redate = chance(0.5) ? 0.05 : 0.0;
  const double giveUp = chance(0.5) ? 0.05 : 0.0;
  const bool leaves = chance(0.5);
  // Claims are dated by the expected arrival at the corridor, up to `ahead` steps from now (the
  // tracker dates a claim from afar by its distance), so the order of claims is not that of their
  // making, and promises given while idle meet claims that precede them.
  const std::int64_t ahead = std::vector<std::int64_t>{0, 5, 20}[uniform(0, 2)];
  const auto dateNow = [&](std::int64_t step) { return step + uniform(0, ahead); };

  std::vector<std::int32_t> group;
  for (int i = 0; i < n; ++i) group.push_back(i);
  std::vector<CorridorHandshake> hs;
  std::vector<Walker> walkers(n);
  int totalPasses = 0;
  for (int i = 0; i < n; ++i) {
    hs.emplace_back(i, 0, group);
    const int passes = static_cast<int>(uniform(1, 3));
    for (int k = 0; k < passes; ++k)
      walkers[i].passes.push_back(Walker::Pass{
          static_cast<std::int8_t>(uniform(0, 1)), uniform(0, heal),
          static_cast<int>(uniform(0, kMaxEnterDelay)), static_cast<int>(uniform(1, kMaxDwell))});
    std::sort(walkers[i].passes.begin(), walkers[i].passes.end(),
              [](const Walker::Pass& a, const Walker::Pass& b) { return a.from < b.from; });
    totalPasses += passes;
  }
  // Some start inside: holders of one direction, and agents of the other direction that start
  // inside too, behind them, with a claim dated -1 (the plan's resolution, fleet_plan.h).
  if (chance(0.3)) {
    const auto held = static_cast<std::int8_t>(uniform(0, 1));
    for (int i = 0; i < n; ++i) {
      Walker& w = walkers[i];
      if (!chance(0.4)) continue;
      w.passes.front().from = 0;
      if (chance(0.5)) {
        w.passes.front().direction = held;
        hs[i].startInside(held);
        w.grantedAt = w.insideAt = 0;
      } else {
        w.passes.front().direction = static_cast<std::int8_t>(1 - held);
        hs[i].claim(w.passes.front().direction, -1);
        w.claimedAt = 0;
      }
    }
  }
  // Members lost on the way: dead from a step on, the verdict reaching each other one later.
  std::vector<std::int64_t> deathAt(n, -1);
  std::vector<std::vector<std::int64_t>> verdictAt(n, std::vector<std::int64_t>(n, -1));
  std::int64_t lastVerdict = 0;
  if (chance(0.3)) {
    const int deaths = static_cast<int>(uniform(1, std::max(1, n / 3)));
    for (int k = 0; k < deaths; ++k) {
      const int who = static_cast<int>(uniform(0, n - 1));
      if (deathAt[who] >= 0) continue;
      deathAt[who] = uniform(0, heal + 30);
      for (int j = 0; j < n; ++j) {
        verdictAt[j][who] = deathAt[who] + uniform(0, kMaxVerdictDelay);
        lastVerdict = std::max(lastVerdict, verdictAt[j][who]);
      }
    }
  }

  Outcome out;
  out.healedAt = heal;
  // Once the network is perfect and every verdict is in, each claim waits at most for the claims
  // ahead of it, of which there are fewer than all passes.
  const std::int64_t settled = std::max(heal + maxDelay, lastVerdict) + 1;
  out.bound = settled + static_cast<std::int64_t>(totalPasses + 1) * kStepsPerClaimAhead;
  // inFlight[k]: the messages due at step k.
  std::vector<std::vector<Message>> inFlight(static_cast<std::size_t>(out.bound + 2));
  std::vector<HandshakeToken> published;
  const auto send = [&](std::int64_t at, int to, std::size_t token) {
    if (at < static_cast<std::int64_t>(inFlight.size()))
      inFlight[static_cast<std::size_t>(at)].push_back(Message{to, token});
  };
  std::int64_t step = 0;
  for (; step <= out.bound; ++step) {
    // Deliver what is due, in random order.
    std::vector<Message>& due = inFlight[static_cast<std::size_t>(step)];
    std::shuffle(due.begin(), due.end(), rng);
    for (const Message& m : due)
      if (!walkers[m.to].dead) hs[m.to].receive(published[m.token]);
    std::vector<Message>().swap(due);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        if (verdictAt[i][j] == step && !walkers[i].dead) hs[i].memberLost(j);
    for (int i = 0; i < n; ++i)
      if (deathAt[i] == step) walkers[i].dead = true;

    // Each live member acts on its intent.
    for (int i = 0; i < n; ++i) {
      Walker& w = walkers[i];
      CorridorHandshake& h = hs[i];
      if (w.dead) continue;
      if (w.done()) {
        // Done with the corridor: some leave the group (and publish that from then on).
        if (leaves && h.status() != HandshakeStatus::kDone) h.leave();
        continue;
      }
      const Walker::Pass& pass = w.passes[w.next];
      if (w.insideAt >= 0) {
        if (step - w.insideAt >= pass.dwell) {
          h.release();
          w.grantedAt = w.insideAt = w.claimedAt = -1;
          ++w.next;
        }
      } else if (w.grantedAt >= 0) {
        if (step < heal && chance(giveUp)) {
          h.release();  // gives the grant up before entering, and claims afresh
          h.claim(pass.direction, dateNow(step));
          w.grantedAt = -1;
          w.claimedAt = step;
        } else if (step - w.grantedAt >= pass.enterDelay) {
          h.entered();
          w.insideAt = step;
        }
      } else if (w.claimedAt >= 0) {
        if (step < heal && chance(redate)) {
          h.claim(pass.direction, dateNow(step));
          w.claimedAt = step;
        }
        if (h.tryEnter()) {
          w.grantedAt = step;
          if (step >= settled)
            out.longestWaitAfterHeal =
                std::max(out.longestWaitAfterHeal, step - std::max(w.claimedAt, settled));
        } else if (const auto b = h.blocker(); b && hs[b->agent].direction() != pass.direction) {
          ++out.oppositeWaits;
        }
      } else if (step >= pass.from) {
        h.claim(pass.direction, dateNow(step));
        w.claimedAt = step;
      }
    }

    // The invariant, among live members.
    int directions = 0;
    for (int i = 0; i < n; ++i) {
      const HandshakeStatus s = hs[i].status();
      if (walkers[i].dead) continue;
      if (s == HandshakeStatus::kGranted || s == HandshakeStatus::kInside)
        directions |= 1 << hs[i].direction();
    }
    if (directions == 3) {
      out.safe = false;
      out.breach = "both directions granted or inside at step " + std::to_string(step);
      return out;
    }

    bool allDone = true;
    for (const Walker& w : walkers) allDone = allDone && (w.dead || w.done());
    if (allDone) break;

    // Every live member publishes; the network delays, loses and duplicates, until it heals.
    for (int i = 0; i < n; ++i) {
      if (walkers[i].dead) continue;
      published.push_back(hs[i].publish());
      const std::size_t token = published.size() - 1;
      for (int j = 0; j < n; ++j) {
        if (j == i) continue;
        if (step >= heal) {
          send(step + 1, j, token);
          continue;
        }
        if (chance(loss)) continue;
        send(step + 1 + uniform(0, maxDelay), j, token);
        if (chance(duplicate)) send(step + 1 + uniform(0, maxDelay), j, token);
      }
    }
  }
  out.finishedAt = step;
  for (const Walker& w : walkers) out.live = out.live && (w.dead || w.done());
  return out;
}

TEST(TokenHandshake, NeverTwoDirectionsUnderAnyDelayLossOrReorderAndEveryClaimIsGrantedOnceHealed) {
  constexpr int kSchedules = 1500;
  int contended = 0;
  std::int64_t longestWait = 0;
  for (int s = 0; s < kSchedules; ++s) {
    const Outcome o = runSchedule(0x5eed0000u + static_cast<std::uint64_t>(s));
    ASSERT_TRUE(o.safe) << "schedule " << s << ": " << o.breach;
    ASSERT_TRUE(o.live) << "schedule " << s << ": claims left at step " << o.finishedAt
                        << " (healed at " << o.healedAt << ", bound " << o.bound << ")";
    if (o.oppositeWaits > 0) ++contended;
    longestWait = std::max(longestWait, o.longestWaitAfterHeal);
  }
  // The schedules must make opposite claims meet, or the invariant is checked on nothing.
  EXPECT_GT(contended, kSchedules / 2);
  RecordProperty("longest_wait_after_heal", static_cast<int>(longestWait));
}

}  // namespace
}  // namespace corca
