// Neighbourhood selection for MAPF-LNS (Li et al. 2021): the agent-based heuristic (the most
// delayed agent and those in its way) and the random one.
#pragma once

#include <vector>

#include "common/mapf/mapf_graph.h"
#include "common/mapf/reservation_table.h"
#include "common/random/splitmix64.h"

namespace corca::mapf {

class NeighbourhoodPicker {
 public:
  NeighbourhoodPicker(const MapfGraph& graph, const DistanceTables& dist, int agentCount);

  // `size` distinct agents, at most the agent count. Agent-based: the most delayed agent not
  // picked recently (a tabu list, as in the paper, so one stubborn agent cannot monopolise the
  // search), then those passing its goal after it could have arrived, then whoever occupies its
  // shortest route within a few steps of when it would be there, then random agents to fill up.
  std::vector<int> agentBased(const std::vector<std::vector<int>>& paths,
                              const ReservationTable& table, int size, SplitMix64& rng);
  std::vector<int> random(int size, SplitMix64& rng);

 private:
  int mostDelayed(const std::vector<std::vector<int>>& paths);
  void addRandom(std::vector<int>& picked, int size, SplitMix64& rng);

  const MapfGraph& graph_;
  const DistanceTables& dist_;
  int agentCount_;
  std::vector<char> tabu_;
  std::vector<char> picked_;
};

}  // namespace corca::mapf
