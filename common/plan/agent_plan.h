// What pre-processing (paper, Algorithm 2) hands one agent: its waypoints and, for the C-ORCA*
// family, its guidance path and the corridor traversals on it.
#pragma once

#include <vector>

#include "common/corridors/dependency_groups.h"
#include "common/geometry/vec2.h"
#include "common/map/grid.h"

namespace corca {

struct AgentPlan {
  std::vector<Vec2> waypoints;        // start first, goal last
  std::vector<Cell> guidance;         // grid guidance path (empty for plain ORCA*)
  std::vector<Traversal> traversals;  // corridor visits along the guidance path, in order
  // Its path starts inside a corridor where an agent of the other direction starts too, and that
  // one holds it (fleet_plan.h): this one claims the corridor before it moves, behind the holder,
  // instead of holding it from the start.
  bool startsBehind = false;
};

}  // namespace corca
