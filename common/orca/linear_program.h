// The incremental 2-D linear program of ORCA (van den Berg et al. 2011, "Reciprocal n-body
// collision avoidance"): the velocity closest to the preferred one inside every half-plane and the
// max-speed disc, with a fallback that minimises the largest penetration of the agent half-planes
// when they leave nothing (obstacle half-planes stay hard while they leave anything).
#pragma once

#include <cstddef>
#include <vector>

#include "common/geometry/vec2.h"

namespace corca {

// The allowed half-plane lies to the left of `direction` through `point`:
// { v : det(direction, v - point) >= 0 }. `direction` has unit length.
struct HalfPlane {
  Vec2 point = Vec2::Zero();
  Vec2 direction = Vec2(1.0, 0.0);
};

// Solves the program over `lines` within a disc of radius `maxSpeed`. The first `obstacleLines`
// entries are hard; the rest may be relaxed together when infeasible. Should the hard lines
// contradict each other, all are relaxed together. `scratch` is reused storage.
Vec2 solveVelocity(const std::vector<HalfPlane>& lines, std::size_t obstacleLines, double maxSpeed,
                   const Vec2& preferred, std::vector<HalfPlane>& scratch);

// Exposed for tests: returns the index of the first line that could not be satisfied
// (lines.size() when all are), leaving in `result` the optimum over the lines before it.
std::size_t linearProgram2(const std::vector<HalfPlane>& lines, double radius,
                           const Vec2& optVelocity, bool directionOpt, Vec2& result);

}  // namespace corca
