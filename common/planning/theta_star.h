// Theta* (Nash et al. 2007): the any-angle grid path that ORCA* follows as its waypoints
// (paper, Related Work: ORCA* as in the public ORCA* code).
#pragma once

#include <optional>
#include <vector>

#include "common/geometry/vec2.h"
#include "common/map/grid.h"

namespace corca {

// How the search tests line of sight. Eager is Theta* itself, one test per neighbour reached.
// Lazy is Lazy Theta* (Nash, Koenig and Tovey 2010): each cell assumes its parent's shortcut when
// reached and tests it once, when expanded, falling back to its best expanded neighbour. It tests
// several times less often and its paths are about as short.
enum class SightTests { kEager, kLazy };

// Waypoints from `start` to `goal` (both included, as given). The search runs over cell centres,
// 8-connected without cutting corners, and shortcuts to a grandparent whenever lineOfSight with
// `radius` holds. nullopt when the goal cell is unreachable.
std::optional<std::vector<Vec2>> thetaStarPath(const Grid& grid, const Vec2& start,
                                               const Vec2& goal, double radius,
                                               SightTests tests = SightTests::kEager);

}  // namespace corca
