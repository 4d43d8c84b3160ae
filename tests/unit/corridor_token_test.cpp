#include "common/protocol/corridor_token.h"

#include <gtest/gtest.h>

#include <random>

#include "common/protocol/claim_digest.h"

namespace corca {
namespace {

CorridorToken claim(int agent, int direction, std::int64_t step,
                    TokenStatus status = TokenStatus::kClaim) {
  return CorridorToken{agent, 0, static_cast<std::int8_t>(direction), step, status};
}

TEST(CorridorToken, OppositeClaimsInTheSameStepLowerIdGoesFirst) {
  const CorridorToken a = claim(3, 0, 5);
  const CorridorToken b = claim(7, 1, 5);
  EXPECT_EQ(evaluateClaim(a, {a, b}, 6, 100), Grant::kGo);
  EXPECT_EQ(evaluateClaim(b, {a, b}, 6, 100), Grant::kWaitOpposite);
}

TEST(CorridorToken, EarlierClaimBeatsLowerId) {
  const CorridorToken early = claim(9, 1, 4);
  const CorridorToken late = claim(2, 0, 5);
  EXPECT_EQ(evaluateClaim(early, {early, late}, 6, 100), Grant::kGo);
  EXPECT_EQ(evaluateClaim(late, {early, late}, 6, 100), Grant::kWaitOpposite);
}

TEST(CorridorToken, SameDirectionWaitsOnlyUntilTheEarlierOneHasEntered) {
  const CorridorToken first = claim(1, 0, 3);
  const CorridorToken second = claim(2, 0, 4);
  EXPECT_EQ(evaluateClaim(second, {first, second}, 6, 100), Grant::kWaitEntering);
  EXPECT_EQ(evaluateClaim(second, {claim(1, 0, 3, TokenStatus::kEntered), second}, 6, 100),
            Grant::kGo);
}

TEST(CorridorToken, AGrantedClaimHoldsBackItsDirectionWhateverTheOrder) {
  // Claims away from the corridor are re-dated every step, so an agent granted by an earlier
  // date can be preceded later by a claim that came nearer: it still goes alone.
  const CorridorToken granted = claim(1, 0, 9, TokenStatus::kGranted);
  const CorridorToken nearer = claim(2, 0, 6);
  EXPECT_EQ(evaluateClaim(nearer, {granted, nearer}, 10, 100), Grant::kWaitEntering);
  EXPECT_EQ(ClaimDigest(std::vector<CorridorToken>{granted, nearer}, 0).evaluate(nearer, 10, 100),
            Grant::kWaitEntering);
}

TEST(CorridorToken, LaterClaimJoinsItsStreamAheadOfAWaitingOppositeClaimUntilTheBatchLimit) {
  const CorridorToken inside = claim(1, 0, 2, TokenStatus::kEntered);
  const CorridorToken waiting = claim(2, 1, 3);
  const CorridorToken joiner = claim(3, 0, 8);
  EXPECT_EQ(evaluateClaim(joiner, {inside, waiting, joiner}, 9, 100), Grant::kGo);
  EXPECT_EQ(evaluateClaim(joiner, {inside, waiting, joiner}, 200, 100), Grant::kWaitOpposite);
  // Without a stream of its own direction inside there is nothing to join.
  EXPECT_EQ(evaluateClaim(joiner, {waiting, joiner}, 9, 100), Grant::kWaitOpposite);
  // And the waiting side never goes while the stream is granted or inside.
  EXPECT_EQ(evaluateClaim(waiting, {inside, waiting}, 9, 100), Grant::kWaitOpposite);
  EXPECT_EQ(evaluateClaim(waiting, {claim(3, 0, 8, TokenStatus::kGranted), waiting}, 9, 100),
            Grant::kWaitOpposite);
}

TEST(CorridorToken, TokensOfOtherCorridorsAndOwnStaleCopiesAreIgnored) {
  const CorridorToken mine = claim(4, 0, 10);
  CorridorToken elsewhere = claim(1, 1, 2);
  elsewhere.corridor = 5;
  EXPECT_EQ(evaluateClaim(mine, {elsewhere, claim(4, 1, 1)}, 12, 100), Grant::kGo);
}

// A message-level simulation of the protocol: tokens sent at step k are seen at k+1, agents claim
// at random times from random sides, enter one step after being granted, stay a random while,
// then stop publishing; some claim from afar and re-date their claims as they come nearer.
// Opposite directions must never be inside together, and everyone gets in.
TEST(CorridorToken, RandomRacesNeverPutOppositeDirectionsInsideTogether) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 200; ++trial) {
    const int agents = 2 + trial % 9;
    const std::int64_t batchLimit = trial % 3 == 0 ? 0 : 15;
    struct Sim {
      int direction = 0;
      std::int64_t claimAt = 0;
      std::int64_t claimStep = -2;  // -2: not claiming yet
      std::int64_t enteredAt = -1;
      int stay = 0;
      bool granted = false;
      bool done = false;
      int away = 0;  // steps from the corridor: such claims are re-dated until it arrives
    };
    std::vector<Sim> sims(static_cast<std::size_t>(agents));
    for (Sim& s : sims) {
      s.direction = static_cast<int>(rng() % 2);
      s.claimAt = static_cast<std::int64_t>(rng() % 20);
      s.stay = 1 + static_cast<int>(rng() % 6);
      // Some agents arrive later, when a stream may already be inside: they may join it.
      if (rng() % 3 == 0) s.claimAt += static_cast<std::int64_t>(rng() % 30);
      if (rng() % 2 == 0) s.away = static_cast<int>(rng() % 12);
    }
    std::vector<CorridorToken> delivered;
    for (std::int64_t step = 0; step < 400; ++step) {
      std::vector<CorridorToken> sent;
      for (int i = 0; i < agents; ++i) {
        Sim& s = sims[static_cast<std::size_t>(i)];
        if (s.done) continue;
        if (s.claimStep == -2) {
          if (step < s.claimAt) continue;
          s.claimStep = step + s.away;
          sent.push_back(claim(i, s.direction, s.claimStep));
          continue;
        }
        if (s.enteredAt >= 0) {
          if (step - s.enteredAt >= s.stay) {
            s.done = true;  // leaves: stops publishing
            continue;
          }
          sent.push_back(claim(i, s.direction, s.claimStep, TokenStatus::kEntered));
          continue;
        }
        const CorridorToken mine = claim(i, s.direction, s.claimStep);
        if (s.granted || evaluateClaim(mine, delivered, step, batchLimit) == Grant::kGo) {
          // Granted: one step to reach the corridor, then inside.
          if (s.granted) {
            s.enteredAt = step;
            sent.push_back(claim(i, s.direction, s.claimStep, TokenStatus::kEntered));
          } else {
            s.granted = true;
            sent.push_back(claim(i, s.direction, s.claimStep, TokenStatus::kGranted));
          }
        } else {
          // Waiting away from the corridor, it edges nearer and its claim is dated afresh.
          if (s.away > 0) {
            --s.away;
            s.claimStep = step + s.away;
          }
          sent.push_back(claim(i, s.direction, s.claimStep));
        }
      }
      int inside[2] = {0, 0};
      for (const Sim& s : sims)
        if (s.enteredAt >= 0 && !s.done) ++inside[s.direction];
      ASSERT_FALSE(inside[0] > 0 && inside[1] > 0) << "trial " << trial << " step " << step;
      delivered = sent;
    }
    for (const Sim& s : sims)
      EXPECT_TRUE(s.done) << "trial " << trial << ": someone never got through";
  }
}

}  // namespace
}  // namespace corca

namespace corca {
namespace {

// A corridor of ten cells, 0 to 9, with an agent parked at cell 5.
CorridorToken parkedAt(int agent, std::int32_t cell) {
  CorridorToken t = claim(agent, 0, 0, TokenStatus::kParked);
  t.reach = cell;
  t.stops = true;
  return t;
}

CorridorToken reaching(CorridorToken t, std::int32_t reach, bool stops) {
  t.reach = reach;
  t.stops = stops;
  return t;
}

TEST(CorridorToken, AParkedAgentHoldsBackOnlyTheClaimsThatMustPassItsCell) {
  const CorridorToken parked = parkedAt(1, 5);
  // Through from either end, or stopping beyond it: in the way.
  for (const CorridorToken& mine :
       {reaching(claim(2, 0, 3), 9, false), reaching(claim(2, 1, 3), 0, false),
        reaching(claim(2, 0, 3), 7, true), reaching(claim(2, 1, 3), -1, false)}) {
    EXPECT_EQ(evaluateClaim(mine, {parked, mine}, 6, 100), Grant::kWaitParked);
    EXPECT_EQ(ClaimDigest(std::vector<CorridorToken>{parked, mine}, 0).evaluate(mine, 6, 100),
              Grant::kWaitParked);
  }
  // Stopping short of it, from either end: free to go.
  for (const CorridorToken& mine :
       {reaching(claim(2, 0, 3), 3, true), reaching(claim(2, 1, 3), 8, true)}) {
    EXPECT_EQ(evaluateClaim(mine, {parked, mine}, 6, 100), Grant::kGo);
  }
  // Parked agents hold nothing: an opposite claim is not held back by one that does not cover it.
  EXPECT_EQ(evaluateClaim(reaching(claim(2, 1, 3), 8, true), {parkedAt(1, 5)}, 6, 100), Grant::kGo);
}

TEST(CorridorToken, AClaimWaitsWhileOneOfItsDirectionStopsInsideShortOfIt) {
  const CorridorToken stopping = reaching(claim(1, 0, 2, TokenStatus::kEntered), 4, true);
  EXPECT_EQ(evaluateClaim(reaching(claim(2, 0, 5), 9, false), {stopping}, 6, 100),
            Grant::kWaitEntering);
  EXPECT_EQ(evaluateClaim(reaching(claim(2, 0, 5), 6, true), {stopping}, 6, 100),
            Grant::kWaitEntering);
  // Stopping before it, it may follow it in.
  EXPECT_EQ(evaluateClaim(reaching(claim(2, 0, 5), 2, true), {stopping}, 6, 100), Grant::kGo);
  // One passing through holds nobody back.
  EXPECT_EQ(evaluateClaim(reaching(claim(2, 0, 5), 9, false),
                          {reaching(claim(1, 0, 2, TokenStatus::kEntered), 9, false)}, 6, 100),
            Grant::kGo);
}

TEST(CorridorToken, AParkedAgentClearsTowardsTheEarliestClaimThatMustPassIt) {
  const CorridorToken parked = parkedAt(1, 5);
  const CorridorToken fromEnd1 = reaching(claim(3, 1, 4), 0, false);
  const CorridorToken fromEnd0 = reaching(claim(4, 0, 7), 9, false);
  const CorridorToken shortOfIt = reaching(claim(5, 0, 1), 2, true);
  EXPECT_EQ(clearingEnd(parked, std::vector<CorridorToken>{fromEnd0, fromEnd1, shortOfIt}),
            std::optional<std::int8_t>(1));
  EXPECT_EQ(clearingEnd(parked, std::vector<CorridorToken>{fromEnd0, shortOfIt}),
            std::optional<std::int8_t>(0));
  // Nobody outside in its way: claims short of it, agents inside, claims from inside.
  CorridorToken inside = fromEnd0;
  inside.status = TokenStatus::kEntered;
  CorridorToken startedInside = fromEnd1;
  startedInside.claimStep = -1;
  EXPECT_FALSE(clearingEnd(parked, std::vector<CorridorToken>{shortOfIt, inside, startedInside}));
}

// The digest that answers claims in constant time must agree with evaluateClaim, the rule as
// written, on every claim: random token sets with every status, both directions, own stale
// copies, other corridors, claim steps that tie, and every reach, stopping or not.
TEST(ClaimDigest, AgreesWithTheRuleOnRandomTokenSets) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> agents(0, 9);
  std::uniform_int_distribution<int> bit(0, 1);
  std::uniform_int_distribution<int> status(0, 3);
  std::uniform_int_distribution<int> claimStep(-1, 6);
  std::uniform_int_distribution<int> reach(-1, 6);
  std::uniform_int_distribution<int> count(0, 12);
  int compared = 0;
  for (int round = 0; round < 3000; ++round) {
    std::vector<CorridorToken> seen;
    for (int n = count(rng); n > 0; --n) {
      CorridorToken t =
          claim(agents(rng), bit(rng), claimStep(rng), static_cast<TokenStatus>(status(rng)));
      if (bit(rng) == 0 && bit(rng) == 0) t.corridor = 1;
      t.reach = reach(rng);
      t.stops = t.reach >= 0 && bit(rng) == 0;
      seen.push_back(t);
    }
    const ClaimDigest digest(seen, 0);
    const std::int64_t step = 8 + bit(rng) * 20;
    for (int agent = 0; agent < 10; ++agent) {
      for (int direction = 0; direction < 2; ++direction) {
        CorridorToken mine = claim(agent, direction, claimStep(rng));
        mine.reach = reach(rng);
        mine.stops = mine.reach >= 0 && bit(rng) == 0;
        ASSERT_EQ(digest.evaluate(mine, step, 10), evaluateClaim(mine, seen, step, 10))
            << "round " << round << " agent " << agent << " direction " << direction;
        ++compared;
      }
    }
  }
  EXPECT_EQ(compared, 3000 * 20);
}

}  // namespace
}  // namespace corca
