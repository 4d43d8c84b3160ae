#include "common/protocol/claim_digest.h"

namespace corca {
namespace {

int slot(std::int8_t direction) {
  return direction == 0 ? 0 : 1;
}

}  // namespace

void ClaimDigest::Senders::add(std::int32_t agent) {
  if (count == 0 || agent != one) ++count;
  if (count == 1) one = agent;
}

void ClaimDigest::Earliest::add(const CorridorToken& t) {
  if (!first || precedes(t, *first)) {
    if (first && first->agent != t.agent) second = first;
    first = t;
  } else if (t.agent != first->agent && (!second || precedes(t, *second))) {
    second = t;
  }
}

const CorridorToken* ClaimDigest::Earliest::notFrom(std::int32_t agent) const {
  if (first && first->agent != agent) return &*first;
  return second ? &*second : nullptr;
}

void ClaimDigest::Lowest::add(std::int32_t value, std::int32_t agent) {
  if (!first || value < first->value) {
    if (first && first->agent != agent) second = first;
    first = Entry{value, agent};
  } else if (agent != first->agent && (!second || value < second->value)) {
    second = Entry{value, agent};
  }
}

std::optional<std::int32_t> ClaimDigest::Lowest::notFrom(std::int32_t agent) const {
  if (first && first->agent != agent) return first->value;
  if (second) return second->value;
  return std::nullopt;
}

ClaimDigest::ClaimDigest(std::span<const CorridorToken> seen, int corridor) {
  for (const CorridorToken& t : seen) {
    if (t.corridor != corridor) continue;
    if (t.status == TokenStatus::kParked) {
      lowestParked.add(t.reach, t.agent);
      highestParked.add(-t.reach, t.agent);
      continue;
    }
    Direction& d = directions_[slot(t.direction)];
    if (t.status != TokenStatus::kClaim && t.stops)
      d.shallowestStop.add(t.direction == 0 ? t.reach : -t.reach, t.agent);
    if (t.status != TokenStatus::kClaim) d.holding.add(t.agent);
    if (t.status == TokenStatus::kEntered) d.inside.add(t.agent);
    if (t.status == TokenStatus::kClaim) d.claims.add(t);
    if (t.status == TokenStatus::kGranted) d.granted.add(t.agent);
  }
}

Grant ClaimDigest::evaluate(const CorridorToken& mine, std::int64_t step,
                            std::int64_t batchLimitSteps) const {
  const Direction& own = directions_[slot(mine.direction)];
  const Direction& opposite = directions_[1 - slot(mine.direction)];
  if (opposite.holding.anyBut(mine.agent)) return Grant::kWaitOpposite;
  // From outside, any parked cell the traversal covers is in its way: the one nearest its end.
  const bool fromOutside = mine.claimStep >= 0;
  if (fromOutside) {
    const bool fromEnd0 = mine.direction == 0;
    const std::optional<std::int32_t> nearest =
        fromEnd0 ? lowestParked.notFrom(mine.agent) : highestParked.notFrom(mine.agent);
    if (nearest && covers(mine, fromEnd0 ? *nearest : -*nearest)) return Grant::kWaitParked;
  }
  // Claims are ordered by claim step first, so the earliest opposite claim is the oldest: if any
  // opposite claim precedes this one, it does, and it is the one that may be starving.
  const CorridorToken* oppositeClaim = opposite.claims.notFrom(mine.agent);
  const bool earlierOppositeWaiting = oppositeClaim && precedes(*oppositeClaim, mine);
  const bool oppositeStarving =
      earlierOppositeWaiting && step - oppositeClaim->claimStep > batchLimitSteps;
  const bool ownStreamInside = own.inside.anyBut(mine.agent);
  if (earlierOppositeWaiting && (!ownStreamInside || oppositeStarving)) return Grant::kWaitOpposite;
  // One granted agent per direction at a time, whatever the order: claims away from the corridor
  // are re-dated, so a later grant may now precede it, and two granted side by side jam the mouth.
  if (own.granted.anyBut(mine.agent)) return Grant::kWaitEntering;
  // One of its own direction stops inside short of where this one goes.
  if (fromOutside) {
    const std::optional<std::int32_t> stop = own.shallowestStop.notFrom(mine.agent);
    if (stop && goesBeyond(mine, mine.direction == 0 ? *stop : -*stop)) return Grant::kWaitEntering;
  }
  // With nobody else granted, whoever else of this direction is outside is still claiming.
  const CorridorToken* ownEarlier = own.claims.notFrom(mine.agent);
  if (ownEarlier && precedes(*ownEarlier, mine)) return Grant::kWaitEntering;
  return Grant::kGo;
}

}  // namespace corca
