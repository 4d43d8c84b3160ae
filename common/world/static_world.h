// What every agent knows before the run starts and never changes: the map, its obstacle segments
// and their index, its corridors, and the run parameters.
#pragma once

#include "common/config/params.h"
#include "common/corridors/corridor_map.h"
#include "common/map/grid.h"
#include "common/orca/obstacle_index.h"

namespace corca {

struct StaticWorld {
  StaticWorld(Grid g, const Params& p)
      : grid(std::move(g)),
        params(p),
        obstacles(grid, extractObstacleSegments(grid), p.obstacleRange),
        corridors(grid) {}

  Grid grid;
  Params params;
  ObstacleIndex obstacles;
  CorridorMap corridors;
};

}  // namespace corca
