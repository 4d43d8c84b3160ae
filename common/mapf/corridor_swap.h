// The swap rule that LaCAM* (Okumura 2023, "Improving LaCAM for scalable eventually optimal
// MAPF") adds to PIBT: in a corridor, pushing an agent ahead only postpones a head-on meeting,
// so the pusher backs off instead, pulling the other along until a branch lets them pass.
#pragma once

#include <vector>

#include "common/mapf/mapf_graph.h"

namespace corca::mapf {

// Reads the configuration through `occupiedNow` (per vertex, the agent there or -1).
class CorridorSwap {
 public:
  CorridorSwap(const MapfGraph& graph, const DistanceTables& dist,
               const std::vector<int>& occupiedNow)
      : graph_(graph), dist_(dist), occupiedNow_(occupiedNow) {}

  // Whether `pusher` at pusherAt driving `puller` at the adjacent pullerAt before it through the
  // corridor gains nothing: the puller never finds a side exit while the pusher still wants to
  // advance, and at the end the puller still wants to get past the pusher.
  bool required(int pusher, int puller, int pusherAt, int pullerAt) const;

  // Whether an agent at `from`, backing away from `towards` along the corridor, reaches a vertex
  // with a side exit where the two can pass (not a dead end, not a loop back).
  bool possible(int towards, int from) const;

 private:
  // Exits from v other than `back`; cells that are dead ends holding an agent parked at its own
  // goal do not count, as that agent must not be asked to move. Sets `exit` to the last found.
  int exits(int v, int back, int& exit) const;

  const MapfGraph& graph_;
  const DistanceTables& dist_;
  const std::vector<int>& occupiedNow_;
};

}  // namespace corca::mapf
