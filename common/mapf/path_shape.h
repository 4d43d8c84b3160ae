// The shape of guidance paths (paper, Pre-Processing: waypoints by string pulling). A 4-connected
// MAPF path has many equally short forms between the same cells, an L as well as a staircase
// along the diagonal, and string pulling (string_pull.h) can only cut a form down to the corners
// it passes: from Ls around obstacles, legs 11-15% longer than ORCA*'s Theta* paths on
// random-64-64-10. Among equally good moves, the planner therefore prefers the cells nearest each
// agent's any-angle path, which pulls into legs within a few percent of it.
#pragma once

#include <span>
#include <vector>

#include "common/geometry/vec2.h"
#include "common/map/grid.h"

namespace corca::mapf {

// Per agent, its Theta* path (theta_star.h) between the centres of its start and goal cells with
// line of sight for `radius`; empty where there is none, so that agent has no preference.
std::vector<std::vector<Vec2>> anyAngleShapes(const Grid& grid, const std::vector<Cell>& starts,
                                              const std::vector<Cell>& goals, double radius);

// Distance from p to the polyline; 0 for an empty one.
double offsetFromShape(std::span<const Vec2> shape, const Vec2& p);

}  // namespace corca::mapf
