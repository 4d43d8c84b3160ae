// The leader's one solve of a fallback group (docs/fallback-protocol.md, "Solve once"): from the
// joins it received (its own included) to the plan it sends. Only the leader runs this; the
// public ORCA*-MAPF has every member solve the same instance, multiplying the cost by the group
// size. The budget is LaCAM nodes and LNS expansions, never time.
#pragma once

#include <cstdint>
#include <vector>

#include "common/protocol/fallback_messages.h"
#include "common/world/static_world.h"

namespace corca {

// Cells of margin around the group's bounding box, so a member's way out of the jam is inside the
// instance. More than the public ORCA*-MAPF's 3 (its observation range): two agents face to face
// in a one-cell aisle have no plan unless the instance reaches the crossing that lets one step
// aside, and in aisle maps that crossing is often further away (docs/benchmarks.md, "Why the
// policy's rules are as they are").
inline constexpr int kFallbackWindowMargin = 5;
// Steps every member gets to reach its start cell, and per plan step after that, before the
// group dissolves. An agent at 1 m/s crosses a cell in 10 steps; the slack covers waiting.
inline constexpr std::int64_t kFallbackStartSteps = 150;
inline constexpr std::int64_t kFallbackStepsPerMove = 30;

struct FallbackSolve {
  FallbackPlan plan;            // recipients, paths and deadline filled; sender and group too
  std::int64_t lacamNodes = 0;  // effort, for reports
  std::string failure;          // why not solved
};

// `members` sorted by sender id, the leader's own join among them; `step` is the solve step.
FallbackSolve solveFallbackGroup(const StaticWorld& world, const FallbackGroupKey& group,
                                 std::int64_t step, const std::vector<FallbackJoin>& members);

}  // namespace corca
