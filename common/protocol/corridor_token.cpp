#include "common/protocol/corridor_token.h"

namespace corca {

Grant evaluateClaim(const CorridorToken& mine, const std::vector<CorridorToken>& seen,
                    std::int64_t step, std::int64_t batchLimitSteps) {
  // A claim from inside (dated -1: it started there, or clears out for a claim) is already past
  // whatever a parked agent or a stopping one could block.
  const bool fromOutside = mine.claimStep >= 0;
  bool oppositeHolding = false;
  bool parkedInTheWay = false;
  bool ownStreamInside = false;
  bool earlierOppositeWaiting = false;
  bool oppositeStarving = false;
  bool earlierOwnOutside = false;
  bool ownStopsShort = false;
  for (const CorridorToken& t : seen) {
    if (t.agent == mine.agent || t.corridor != mine.corridor) continue;
    if (t.status == TokenStatus::kParked) {
      parkedInTheWay = parkedInTheWay || (fromOutside && covers(mine, t.reach));
    } else if (t.direction != mine.direction) {
      if (t.status != TokenStatus::kClaim) {
        oppositeHolding = true;  // granted or inside
      } else if (precedes(t, mine)) {
        earlierOppositeWaiting = true;
        oppositeStarving = oppositeStarving || step - t.claimStep > batchLimitSteps;
      }
    } else {
      if (t.status == TokenStatus::kEntered) ownStreamInside = true;
      if (t.status == TokenStatus::kGranted ||
          (t.status == TokenStatus::kClaim && precedes(t, mine)))
        earlierOwnOutside = true;
      if (t.status != TokenStatus::kClaim && t.stops && fromOutside && goesBeyond(mine, t.reach))
        ownStopsShort = true;
    }
  }
  if (oppositeHolding) return Grant::kWaitOpposite;
  if (parkedInTheWay) return Grant::kWaitParked;
  if (earlierOppositeWaiting && (!ownStreamInside || oppositeStarving)) return Grant::kWaitOpposite;
  if (earlierOwnOutside || ownStopsShort) return Grant::kWaitEntering;
  return Grant::kGo;
}

std::optional<std::int8_t> clearingEnd(const CorridorToken& parked,
                                       std::span<const CorridorToken> seen) {
  const CorridorToken* first = nullptr;
  for (const CorridorToken& t : seen) {
    if (t.agent == parked.agent || t.corridor != parked.corridor || t.claimStep < 0) continue;
    if (t.status != TokenStatus::kClaim && t.status != TokenStatus::kGranted) continue;
    if (covers(t, parked.reach) && (!first || precedes(t, *first))) first = &t;
  }
  if (!first) return std::nullopt;
  return first->direction;
}

}  // namespace corca
