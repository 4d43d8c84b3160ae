// The graph of classical MAPF on the paper's grid: free cells as vertices, 4-connected moves plus
// waiting, and the per-goal BFS distance tables that PIBT, LaCAM and the LNS use as heuristics.
#pragma once

#include <cstdint>
#include <map>
#include <span>
#include <vector>

#include "common/map/grid.h"

namespace corca::mapf {

// Vertices are grid cell indices (Grid::index) so paths convert back without a lookup table.
class MapfGraph {
 public:
  explicit MapfGraph(const Grid& grid);

  const Grid& grid() const { return *grid_; }
  int cellCount() const { return static_cast<int>(first_.size()) - 1; }
  bool free(int v) const { return v >= 0 && v < cellCount() && grid_->free(grid_->cellOf(v)); }
  // Free 4-neighbours in kFourNeighbourOffsets order, so every search sees the same order.
  std::span<const int> neighbours(int v) const {
    return std::span<const int>(adjacency_.data() + first_[v],
                                static_cast<std::size_t>(first_[v + 1] - first_[v]));
  }
  bool adjacent(int u, int v) const;

 private:
  const Grid* grid_;
  std::vector<int> first_;  // CSR offsets into adjacency_, cellCount() + 1 entries
  std::vector<int> adjacency_;
};

// One BFS table per distinct goal, shared by the agents heading there; equal to bfsDistances
// from the goal (the grid is undirected).
class DistanceTables {
 public:
  DistanceTables(const MapfGraph& graph, const std::vector<int>& goals);

  // Moves from v to agent's goal, kUnreachable (-1) where there is no way.
  int dist(int agent, int v) const { return (*table_[static_cast<std::size_t>(agent)])[v]; }
  const std::vector<int>& table(int agent) const {
    return *table_[static_cast<std::size_t>(agent)];
  }

 private:
  std::map<int, std::vector<int>> byGoal_;  // node-based, so the pointers below stay valid
  std::vector<const std::vector<int>*> table_;
};

}  // namespace corca::mapf
