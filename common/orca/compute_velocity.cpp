#include "common/orca/compute_velocity.h"

#include <algorithm>

namespace corca {

Vec2 computeOrcaVelocity(const MovingDisc& self, const Vec2& preferred,
                         const std::vector<MovingDisc>& neighbours, const ObstacleIndex& obstacles,
                         const Grid& grid, const Params& params, OrcaScratch& scratch,
                         const std::vector<ObstacleSegment>& extraWalls) {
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
  for (const ObstacleSegment& wall : extraWalls) {
    if (onFreeSide(wall, self.position)) {
      addObstacleLine(self, radius, params.wallHorizon(), wall, scratch.lines);
    }
  }
  const std::size_t obstacleLines = scratch.lines.size();

  // Agents keep radius plus margin apart. Inside each other's margin ORCA's collision case pushes
  // them apart within a step; the margin, not the true radius, absorbs the penetration that the
  // relaxed program allows in dense crowds, so true contacts stay rare.
  const double combined = 2.0 * radius;
  for (const MovingDisc& other : neighbours) {
    scratch.lines.push_back(agentLine(self, other, combined, params.timeHorizon, params.dt));
  }
  return solveVelocity(scratch.lines, obstacleLines, params.maxSpeed, preferred, scratch.projected);
}

}  // namespace corca
