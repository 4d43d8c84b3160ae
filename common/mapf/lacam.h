// LaCAM, Lazy Constraints Addition search for MAPF (Okumura 2023): a depth-first search over
// configurations whose successors PIBT generates lazily, one per low-level constraint set.
#pragma once

#include <cstdint>
#include <vector>

#include "common/mapf/mapf_graph.h"

namespace corca::mapf {

struct LacamResult {
  bool solved = false;
  bool exhausted = false;  // the whole search space was explored: no solution exists
  // configs[t][i] = vertex of agent i at time t, from the starts to the goals; empty unless solved.
  std::vector<std::vector<int>> configs;
  std::int64_t nodes = 0;  // high-level nodes generated, the root included
};

// Searches until the first configuration with everyone at their goal, until maxNodes high-level
// nodes exist, or until kCallsPerNode * maxNodes PIBT calls (lacam.cpp) were made, so a search
// stuck among known configurations stops too. Goals must be distinct and reachable; `seed` fixes
// every tie-break.
LacamResult solveLacam(const MapfGraph& graph, const DistanceTables& dist,
                       const std::vector<int>& starts, const std::vector<int>& goals,
                       std::int64_t maxNodes, std::uint64_t seed);

}  // namespace corca::mapf
