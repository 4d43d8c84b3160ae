// The guidance planner of C-ORCA*: a classical MAPF solution on the 4-connected grid, found by
// LaCAM (Okumura 2023) with PIBT (Okumura et al. 2022) and improved by MAPF-LNS (Li et al. 2021).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/map/grid.h"
#include "common/mapf/conflicts.h"

namespace corca {

// Budgets count search effort, never time, so equal inputs give equal results everywhere. The
// defaults keep 200 agents on the 64x64 benchmark maps well under a second and 1000 agents on
// warehouse-20-40-10-2-1 under five (Release build, 2 cores).
struct GuidanceOptions {
  // High-level LaCAM nodes (configurations) to generate before giving up.
  std::int64_t maxLacamNodes = 20000;
  // LNS iterations (neighbourhoods replanned); fewer when every agent already travels its
  // shortest path or the expansion budget below runs out first.
  std::int64_t lnsIterations = 4000;
  int lnsNeighbourhood = 8;
  // SIPP expansions that all LNS iterations share: lnsExpansions + lnsExpansionsPerAgent * agents.
  // An iteration costs more the more agents there are (longer, more crowded paths), so this is
  // what scales the iterations down for large instances: at 200 agents the budget allows a few
  // thousand iterations, at 1000 agents on the warehouse a few hundred.
  std::int64_t lnsExpansions = 1000000;
  std::int64_t lnsExpansionsPerAgent = 2500;
  std::uint64_t seed = 1;
  // Line-of-sight radius of the any-angle shapes that the paths take among equally good ones
  // (path_shape.h); 0 leaves the shape to the search's fixed tie-breaks. The -MAPF fallback
  // does so: its agents move cell by cell, so a path's form costs them nothing.
  double shapeRadius = 0.0;
};

struct GuidanceResult {
  bool solved = false;  // a conflict-free solution that brings everyone to their goal
  std::string failure;  // why not, when !solved
  // paths[i][t] = cell of agent i at time t, t = 0..T_i, last = goal, trailing waits at the goal
  // trimmed. When !solved: each agent's individual shortest path instead, or just its start
  // where it has none.
  std::vector<std::vector<Cell>> paths;
  std::int64_t sumOfCosts = 0;     // sum over agents of the time of final arrival at the goal
  std::int64_t sumOfShortest = 0;  // sum of individual shortest path lengths (a lower bound)
  std::int64_t lacamNodes = 0;     // effort actually used, for reports
  std::int64_t lnsIterationsRun = 0;
};

// Agents keep occupying their goal after arriving, so a solution never routes anyone through a
// goal cell after its owner has settled there. Invalid inputs (a count mismatch, a start or goal
// off the free cells, duplicate starts or goals, an unreachable goal) give solved = false with
// a reason; they are expected to be rejected earlier, this only keeps them harmless.
GuidanceResult planGuidance(const Grid& grid, const std::vector<Cell>& starts,
                            const std::vector<Cell>& goals, const GuidanceOptions& options);

}  // namespace corca
