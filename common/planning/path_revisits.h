// The paper's Pre-Processing hands each agent its MAPF guidance path. A discrete plan may step an
// agent aside and back, or through a corridor and back again, to let others pass at the right
// time step; a continuous agent keeps no schedule, so those loops only add traversals (claims
// for corridors it need not cross) and waypoints (legs back and forth). They are cut here.
#pragma once

#include <vector>

#include "common/map/grid.h"

namespace corca {

// `path` without its loops and waits: from each cell the path jumps to that cell's last visit, so
// every cell appears once, in the order of last visits. Consecutive cells stay 4-neighbours when
// they were in `path`; the first and last cells are kept.
std::vector<Cell> withoutRevisits(const std::vector<Cell>& path);

}  // namespace corca
