// MAPF-LNS (Li et al. 2021): large neighbourhood search that improves a conflict-free solution
// by replanning a few agents at a time with prioritised planning (SIPP).
#pragma once

#include <cstdint>
#include <vector>

#include "common/geometry/vec2.h"
#include "common/mapf/mapf_graph.h"

namespace corca::mapf {

struct LnsOptions {
  std::int64_t iterations = 0;
  int neighbourhood = 8;
  // SIPP expansions over all iterations; the search stops early when they run out.
  std::int64_t maxExpansions = 0;
  std::uint64_t seed = 1;
};

struct LnsStats {
  std::int64_t iterations = 0;  // iterations started
  std::int64_t accepted = 0;    // of them, those that lowered the sum of costs
  std::int64_t expansions = 0;
  std::int64_t reshaped = 0;  // paths the final pass replaced (see improveByLns)
};

// paths[i][t] = vertex of agent i at time t, ending at its goal with trailing waits trimmed,
// free of conflicts. Every accepted change lowers the sum of costs and keeps it conflict-free,
// so the result is never worse. Stops after `iterations`, when the expansions run out, or when
// every agent already travels its shortest path.
//
// With `shapes` (per agent, path_shape.h), every replanning prefers paths near the agent's shape,
// and a final pass replans each agent once more against all the others, no later than before:
// the paths LaCAM gave and LNS kept take the shape too. That pass costs one search per agent, on
// top of maxExpansions.
LnsStats improveByLns(const MapfGraph& graph, const DistanceTables& dist,
                      std::vector<std::vector<int>>& paths, const LnsOptions& options,
                      const std::vector<std::vector<Vec2>>& shapes = {});

}  // namespace corca::mapf
