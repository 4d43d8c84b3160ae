// The corridor-token rule (corridor_token.h) evaluated from a digest of one corridor's tokens.
// Every claimant of a corridor receives the same tokens; when a whole crowd waits for one
// corridor (a single opening between two crowded halves of a map), checking each claim against
// every token costs the square of the crowd per step. The digest keeps only what the rule looks
// at, gathered once per corridor and step, and answers each claim in constant time with the same
// verdict.
#pragma once

#include <cstdint>
#include <optional>
#include <span>

#include "common/protocol/corridor_token.h"

namespace corca {

// Where a corridor tracker gets the verdict on its claim: the rule applied to the tokens
// delivered this step for the claim's corridor.
class ClaimVerdicts {
 public:
  virtual ~ClaimVerdicts() = default;
  virtual Grant evaluate(const CorridorToken& mine, std::int64_t step,
                         std::int64_t batchLimitSteps) const = 0;
  // For an agent parked inside the corridor: clearingEnd (corridor_token.h) on the same tokens.
  virtual std::optional<std::int8_t> clearingEnd(const CorridorToken& parked) const = 0;
};

class ClaimDigest {
 public:
  ClaimDigest() = default;
  // The tokens in `seen` that belong to `corridor`.
  ClaimDigest(std::span<const CorridorToken> seen, int corridor);

  Grant evaluate(const CorridorToken& mine, std::int64_t step, std::int64_t batchLimitSteps) const;

 private:
  // Senders of some kind of token: enough to tell whether anyone other than a given agent sent one.
  struct Senders {
    int count = 0;
    std::int32_t one = -1;
    void add(std::int32_t agent);
    bool anyBut(std::int32_t agent) const { return count > 1 || (count == 1 && one != agent); }
  };
  // The earliest token and the earliest one of another agent: the earliest that is not a given
  // agent's own is one of the two.
  struct Earliest {
    std::optional<CorridorToken> first;
    std::optional<CorridorToken> second;
    void add(const CorridorToken& t);
    const CorridorToken* notFrom(std::int32_t agent) const;
  };
  // The lowest value and the lowest of another agent: the lowest that is not a given agent's own
  // is one of the two.
  struct Lowest {
    struct Entry {
      std::int32_t value;
      std::int32_t agent;
    };
    std::optional<Entry> first;
    std::optional<Entry> second;
    void add(std::int32_t value, std::int32_t agent);
    std::optional<std::int32_t> notFrom(std::int32_t agent) const;
  };
  struct Direction {
    Senders holding;  // granted or inside
    Senders inside;   // entered
    Senders granted;  // granted, not yet inside
    Earliest claims;  // still claiming
    // Granted or inside and stopping inside: the shallowest stop, seen from this direction's
    // entry end (the lowest index for direction 0, the highest, negated, for direction 1).
    Lowest shallowestStop;
  };
  Direction directions_[2];
  Lowest lowestParked;   // parked cells
  Lowest highestParked;  // parked cells, negated
};

}  // namespace corca
