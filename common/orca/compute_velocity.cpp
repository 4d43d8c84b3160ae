#include "common/orca/compute_velocity.h"

#include <algorithm>

namespace corca {

Vec2 computeOrcaVelocity(const MovingDisc& self, const Vec2& preferred,
                         const std::vector<MovingDisc>& neighbours, const ObstacleIndex& obstacles,
                         const Grid& grid, const Params& params, OrcaScratch& scratch,
                         const std::vector<ObstacleSegment>& extraWalls,
                         std::span<const double> combinedRadii,
                         std::span<const HalfPlane> velocityLimits) {
  const double radius = params.velocityRadius();
  const double rangeSq = params.obstacleRange * params.obstacleRange;

  // Nearest segments first: the coverage test in addObstacleLine relies on it.
  scratch.segments.clear();
  for (std::uint32_t id : obstacles.candidates(grid.cellAt(self.position))) {
    const ObstacleSegment& seg = obstacles.segments()[id];
    if (!onFreeSide(seg, self.position)) continue;  // seen from behind
    const double d = distSqPointSegment(seg.a, seg.b, self.position);
    if (d < rangeSq) scratch.segments.emplace_back(d, id);
  }
  std::sort(scratch.segments.begin(), scratch.segments.end());

  scratch.lines.clear();
  for (const auto& [d, id] : scratch.segments) {
    addObstacleLine(self, radius, params.wallHorizon(), obstacles.segments()[id], scratch.lines);
  }
  scratch.lines.insert(scratch.lines.end(), velocityLimits.begin(), velocityLimits.end());
  const std::size_t obstacleLines = scratch.lines.size();
  // Extra walls (a corridor mouth a waiting agent must not cross) are soft: when the program is
  // infeasible they give way together with the agent lines. Kept hard, a crowd pressing a waiting
  // agent against its mouth squeezed it into true contact with a neighbour.
  for (const ObstacleSegment& wall : extraWalls) {
    if (onFreeSide(wall, self.position)) {
      addObstacleLine(self, radius, params.wallHorizon(), wall, scratch.lines);
    }
  }

  // Agents keep radius plus margin apart. Inside each other's margin ORCA's collision case pushes
  // them apart within a step; the margin, not the true radius, absorbs the penetration that the
  // relaxed program allows in dense crowds, so true contacts stay rare.
  for (std::size_t k = 0; k < neighbours.size(); ++k) {
    const double combined = k < combinedRadii.size() ? combinedRadii[k] : 2.0 * radius;
    scratch.lines.push_back(
        agentLine(self, neighbours[k], combined, params.timeHorizon, params.dt));
  }
  return solveVelocity(scratch.lines, obstacleLines, params.maxSpeed, preferred, scratch.projected);
}

}  // namespace corca
