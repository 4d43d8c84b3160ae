// PIBT, Priority Inheritance with Backtracking (Okumura et al. 2022), used as LaCAM's
// configuration generator: one synchronous step for all agents, partly fixed by constraints,
// with the corridor swap of LaCAM* (see corridor_swap.h).
#pragma once

#include <utility>
#include <vector>

#include "common/mapf/corridor_swap.h"
#include "common/mapf/mapf_graph.h"
#include "common/random/splitmix64.h"

namespace corca::mapf {

// An (agent, vertex) pair that the next configuration must contain.
using StepConstraint = std::pair<int, int>;

class Pibt {
 public:
  // The graph and tables must outlive the generator. Scratch space is sized once here so each
  // step costs time in the number of agents, not the number of cells.
  Pibt(const MapfGraph& graph, const DistanceTables& dist);

  // Computes `to`, a configuration one step after `from` without vertex or swap conflicts, that
  // honours every constraint; agents are served in `order` (highest priority first) and prefer
  // the neighbour closest to their goal, ties broken by `rng`. Returns false (and leaves `to`
  // unspecified) when the constraints contradict each other or an agent cannot be served.
  bool generate(const std::vector<int>& from, const std::vector<int>& order,
                const std::vector<StepConstraint>& constraints, SplitMix64& rng,
                std::vector<int>& to);

 private:
  bool applyConstraints(const std::vector<StepConstraint>& constraints);
  bool push(int agent);
  // The agent to pull along when `agent` should back off from `target` (CorridorSwap), or -1.
  int swapPartner(int agent, int target) const;
  void clear();

  const MapfGraph& graph_;
  const DistanceTables& dist_;
  std::vector<int> occupiedNow_;   // per vertex: the agent there in `from`, or -1
  std::vector<int> occupiedNext_;  // per vertex: the agent reserving it in `to`, or -1
  CorridorSwap swap_;
  const std::vector<int>* from_ = nullptr;
  std::vector<int>* to_ = nullptr;
  SplitMix64* rng_ = nullptr;
};

}  // namespace corca::mapf
