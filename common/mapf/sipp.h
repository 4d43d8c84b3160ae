// Safe Interval Path Planning, SIPP (Phillips and Likhachev 2011): the low-level planner of
// prioritised planning inside MAPF-LNS, one agent against a reservation table of the others.
// Waiting collapses into intervals, so crowded maps cost far fewer expansions than space-time A*.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "common/geometry/vec2.h"
#include "common/mapf/mapf_graph.h"
#include "common/mapf/reservation_table.h"
#include "common/mapf/state_map.h"

namespace corca::mapf {

struct SippResult {
  bool found = false;
  std::vector<int> path;  // path[t], t = 0..arrival, ending where the agent can stay for good
  std::int64_t expansions = 0;
};

// Reuses its buffers between searches.
class Sipp {
 public:
  explicit Sipp(const MapfGraph& graph)
      : graph_(graph),
        offsets_(static_cast<std::size_t>(graph.cellCount())),
        offsetSearch_(static_cast<std::size_t>(graph.cellCount()), 0) {}

  // A path of earliest final arrival from start (at time 0) to goal that meets nobody in `table`
  // and after which nobody in `table` passes the goal, if that arrival is at most maxArrival;
  // `dist` is the goal's BFS table. Of equally good paths it takes one near `shape`, the agent's
  // any-angle path (path_shape.h), when one is given. Gives up after maxExpansions expansions.
  SippResult plan(const ReservationTable& table, const std::vector<int>& dist, int start, int goal,
                  int maxArrival, std::int64_t maxExpansions, std::span<const Vec2> shape = {});

 private:
  struct Node {
    int vertex;
    int arrival;
    int intervalEnd;  // identifies the safe interval: intervals of a vertex are disjoint
    int parent;
    bool closed;
  };
  struct OpenEntry {
    int f;
    int h;          // distance to the goal, the first tie-breaker
    double offset;  // distance from the shape, the second
    int node;
  };

  void reach(int vertex, int arrival, int intervalEnd, int parent, int f, int h);

  // The distance of vertex v from the shape, computed once per search.
  double offset(int v);

  const MapfGraph& graph_;
  std::span<const Vec2> shape_;
  std::vector<double> offsets_;  // per vertex, valid where offsetSearch_ is search_
  std::vector<std::uint32_t> offsetSearch_;
  std::uint32_t search_ = 0;
  std::vector<Node> nodes_;
  std::vector<OpenEntry> open_;
  StateMap best_;  // (vertex, interval) -> node with the earliest arrival so far
};

}  // namespace corca::mapf
