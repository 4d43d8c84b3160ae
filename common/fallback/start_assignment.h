// Start cells of a fallback plan (docs/fallback-protocol.md): every member gets its own free cell
// next to it, by the assignment of least total distance. The public ORCA*-MAPF lets each member
// take its nearest cell greedily; members whose cells lie past each other then have to swap,
// which ORCA cannot do, and the group livelocks (../shared/notes/peer-baseline.md). In an
// assignment of least total Euclidean distance no two straight legs cross: crossing legs could be
// exchanged for a shorter total (triangle inequality), so nobody has to pass anybody.
#pragma once

#include <optional>
#include <vector>

#include "common/map/grid.h"

namespace corca {

// Cells of `grid` within one cell (8-neighbourhood) of each position are the candidates; returns
// one cell per position, all distinct, minimising the summed distance from positions to cell
// centres, or nullopt when some position has no candidate left.
std::optional<std::vector<Cell>> assignStartCells(const Grid& grid,
                                                  const std::vector<Vec2>& positions);

// The assignment problem on a rows x columns cost matrix (rows <= columns, row-major): the column
// of each row, distinct, of least total cost (Hungarian method with potentials, O(rows^2 columns)).
std::vector<int> minCostAssignment(const std::vector<double>& cost, int rows, int columns);

}  // namespace corca
