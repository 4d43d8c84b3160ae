// Corridor-occupancy tokens (paper, Dependency Detection and Algorithm 4): how agents agree, by
// messages only, who may be inside a corridor. Protocol (docs/corridor-tokens.md):
//  - An agent approaching a corridor of its plan publishes a token every step, first as a claim,
//    then, once inside, as entered; it stops publishing after it has left. Absence is release.
//  - Tokens sent at step k are seen at step k+1 by every agent whose plan uses the corridor.
//  - Claims are totally ordered by (claim step, agent id); the claim step dates the sender's
//    arrival at the corridor (corridor_tracker.h). A claim may proceed when no token of the
//    opposite direction precedes it or is granted or inside (cross-corridor dependency), and no
//    earlier claim of its own direction is still outside and no other one granted
//    (enter-corridor dependency).
//  - A claim may also join a stream of its own direction already inside, ahead of earlier
//    opposite claims (the paper's trailing agents), unless one of those has waited longer than
//    the batch limit: streams keep the corridor busy in one direction instead of switching at
//    every agent, and the limit keeps the other side from starving.
//  - An agent parked at its goal inside a corridor publishes a parked token with its cell. It has
//    no direction and holds nothing, but it is in the way of every claim whose traversal covers
//    its cell: such a claim waits, and the parked agent clears out through the claimant's end
//    with a claim of its own dated -1 (it is inside already), then claims its way back in.
//  - A claim also waits while an agent of its own direction that stops inside the corridor (its
//    goal is there) is granted or inside, short of where the claim goes: it would be parked in
//    the way of an agent that followed it in.
// Everyone evaluates the same rule on the same messages; a joiner needs a token of its direction
// inside one step earlier, which every opposite claimer sees too and waits for, so two opposite
// directions are never granted together (docs/corridor-tokens.md).
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace corca {

enum class TokenStatus : std::uint8_t {
  kClaim = 0,    // approaching: wants to enter, or waiting to
  kEntered = 1,  // inside the corridor
  kGranted = 2,  // may enter and is about to
  kParked = 3,   // parked at its goal inside the corridor, at cell `reach`
};

struct CorridorToken {
  std::int32_t agent = 0;
  std::int32_t corridor = -1;
  std::int8_t direction = 0;   // 0: from end 0 towards end 1, 1: the opposite
  std::int64_t claimStep = 0;  // the sender's arrival at the corridor; -1: started inside
  TokenStatus status = TokenStatus::kClaim;
  // How far into the corridor the traversal goes: the index (in the corridor's cells, end 0
  // first) of the deepest cell it occupies, counted from the end it enters by (its direction);
  // -1: the whole corridor. A parked token's is its own cell.
  std::int32_t reach = -1;
  bool stops = false;  // the traversal ends inside, at `reach` (its goal is there)
};

// Whether a traversal entering by end `t.direction` with `t.reach` passes the cell `index`.
inline bool covers(const CorridorToken& t, std::int32_t index) {
  return t.reach < 0 || (t.direction == 0 ? index <= t.reach : index >= t.reach);
}

// Whether `t` goes further into the corridor than a same-direction agent stopping at `index`.
inline bool goesBeyond(const CorridorToken& t, std::int32_t index) {
  return t.reach < 0 || (t.direction == 0 ? t.reach > index : t.reach < index);
}

// The total order of claims.
inline bool precedes(const CorridorToken& a, const CorridorToken& b) {
  return a.claimStep != b.claimStep ? a.claimStep < b.claimStep : a.agent < b.agent;
}

enum class Grant {
  kGo,            // may enter
  kWaitOpposite,  // an opposite-direction token holds or precedes it
  kWaitEntering,  // an earlier same-direction claim has not entered yet
  kWaitParked,    // an agent parked inside is in its way
};

// The rule as written, token by token; runs answer claims from ClaimDigest (claim_digest.h), which
// a property test holds to this. `seen` are the tokens delivered at `step` for `mine.corridor`
// (others and stale copies of its own are ignored). Joining a stream is allowed while every
// opposite claim it would overtake was sent no more than `batchLimitSteps` before `step`.
Grant evaluateClaim(const CorridorToken& mine, const std::vector<CorridorToken>& seen,
                    std::int64_t step, std::int64_t batchLimitSteps);

// For an agent parked inside the corridor (`parked`, its parked token): the end to clear out
// through, that of the earliest claim from outside whose traversal covers its cell; nullopt
// when no claim is in its way.
std::optional<std::int8_t> clearingEnd(const CorridorToken& parked,
                                       std::span<const CorridorToken> seen);

}  // namespace corca
