// ComputeVelocity of the paper's Algorithm 1 (line 9): the ORCA* step that turns a preferred
// velocity into a collision-free one given the neighbours seen and the static segments nearby.
#pragma once

#include <span>
#include <vector>

#include "common/config/params.h"
#include "common/orca/linear_program.h"
#include "common/orca/obstacle_index.h"
#include "common/orca/orca_lines.h"

namespace corca {

// Reusable buffers so the per-step hot path does not allocate.
struct OrcaScratch {
  std::vector<HalfPlane> lines;
  std::vector<HalfPlane> projected;
  std::vector<std::pair<double, std::uint32_t>> segments;
};

// `neighbours` are the neighbours to avoid, nearest first (already limited to maxNeighbours).
// `extraWalls` are temporary walls of this agent alone (a corridor mouth it must not enter),
// relaxed with the agent lines when the program is infeasible. `combinedRadii`, when not empty,
// gives the distance to keep from each neighbour instead of twice params.velocityRadius().
// `velocityLimits`, when not empty, are hard half-planes on the velocity itself, kept like the
// walls' (the velocities a base that is not holonomic can track, common/kinematics).
Vec2 computeOrcaVelocity(const MovingDisc& self, const Vec2& preferred,
                         const std::vector<MovingDisc>& neighbours, const ObstacleIndex& obstacles,
                         const Grid& grid, const Params& params, OrcaScratch& scratch,
                         const std::vector<ObstacleSegment>& extraWalls = {},
                         std::span<const double> combinedRadii = {},
                         std::span<const HalfPlane> velocityLimits = {});

}  // namespace corca
