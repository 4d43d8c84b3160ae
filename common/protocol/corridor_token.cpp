#include "common/protocol/corridor_token.h"

namespace corca {

Grant evaluateClaim(const CorridorToken& mine, const std::vector<CorridorToken>& seen,
                    std::int64_t step, std::int64_t batchLimitSteps) {
  bool ownStreamInside = false;
  bool earlierOppositeWaiting = false;
  bool oppositeStarving = false;
  bool earlierOwnOutside = false;
  for (const CorridorToken& t : seen) {
    if (t.agent == mine.agent || t.corridor != mine.corridor) continue;
    if (t.direction != mine.direction) {
      if (t.status != TokenStatus::kClaim) return Grant::kWaitOpposite;  // granted or inside
      if (precedes(t, mine)) {
        earlierOppositeWaiting = true;
        oppositeStarving = oppositeStarving || step - t.claimStep > batchLimitSteps;
      }
    } else if (t.status == TokenStatus::kEntered) {
      ownStreamInside = true;
    } else if (t.status == TokenStatus::kGranted || precedes(t, mine)) {
      earlierOwnOutside = true;
    }
  }
  if (earlierOppositeWaiting && (!ownStreamInside || oppositeStarving)) return Grant::kWaitOpposite;
  if (earlierOwnOutside) return Grant::kWaitEntering;
  return Grant::kGo;
}

}  // namespace corca
