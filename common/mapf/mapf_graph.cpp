#include "common/mapf/mapf_graph.h"

#include <algorithm>

#include "common/planning/grid_search.h"

namespace corca::mapf {

MapfGraph::MapfGraph(const Grid& grid) : grid_(&grid) {
  const int n = grid.cellCount();
  first_.reserve(static_cast<std::size_t>(n) + 1);
  adjacency_.reserve(static_cast<std::size_t>(n) * 4);
  for (int v = 0; v < n; ++v) {
    first_.push_back(static_cast<int>(adjacency_.size()));
    const Cell c = grid.cellOf(v);
    if (grid.blocked(c)) continue;
    for (const Cell& o : kFourNeighbourOffsets) {
      const Cell nb{c.x + o.x, c.y + o.y};
      if (grid.free(nb)) adjacency_.push_back(grid.index(nb));
    }
  }
  first_.push_back(static_cast<int>(adjacency_.size()));
}

bool MapfGraph::adjacent(int u, int v) const {
  const std::span<const int> nb = neighbours(u);
  return std::find(nb.begin(), nb.end(), v) != nb.end();
}

DistanceTables::DistanceTables(const MapfGraph& graph, const std::vector<int>& goals) {
  table_.reserve(goals.size());
  std::vector<int> queue;
  queue.reserve(static_cast<std::size_t>(graph.cellCount()));
  for (int goal : goals) {
    auto it = byGoal_.find(goal);
    if (it == byGoal_.end()) {
      // The same distances as bfsDistances, over the adjacency lists: with a table per agent,
      // skipping its per-neighbour bounds checks and index arithmetic matters (about 5x on a
      // 321x123 warehouse with 1000 agents).
      std::vector<int> dist(static_cast<std::size_t>(graph.cellCount()), kUnreachable);
      queue.clear();
      if (graph.free(goal)) {
        dist[goal] = 0;
        queue.push_back(goal);
      }
      for (std::size_t head = 0; head < queue.size(); ++head) {
        const int v = queue[head];
        for (int u : graph.neighbours(v)) {
          if (dist[u] != kUnreachable) continue;
          dist[u] = dist[v] + 1;
          queue.push_back(u);
        }
      }
      it = byGoal_.emplace(goal, std::move(dist)).first;
    }
    table_.push_back(&it->second);
  }
}

}  // namespace corca::mapf
