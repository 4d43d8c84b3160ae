#include "common/planning/grid_search.h"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <unordered_map>

#include "common/planning/open_list.h"

namespace corca {
namespace {

using Entry = OpenEntry<int>;

int manhattan(Cell a, Cell b) {
  return std::abs(a.x - b.x) + std::abs(a.y - b.y);
}

}  // namespace

std::vector<int> bfsDistances(const Grid& grid, Cell source) {
  std::vector<int> dist(static_cast<std::size_t>(grid.cellCount()), kUnreachable);
  if (grid.blocked(source)) return dist;
  std::vector<int> queue;
  queue.reserve(dist.size());
  dist[grid.index(source)] = 0;
  queue.push_back(grid.index(source));
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const Cell c = grid.cellOf(queue[head]);
    const int next = dist[queue[head]] + 1;
    for (const Cell& o : kFourNeighbourOffsets) {
      const Cell n{c.x + o.x, c.y + o.y};
      if (grid.blocked(n) || dist[grid.index(n)] != kUnreachable) continue;
      dist[grid.index(n)] = next;
      queue.push_back(grid.index(n));
    }
  }
  return dist;
}

std::optional<std::vector<Cell>> shortestPath4(const Grid& grid, Cell start, Cell goal) {
  if (grid.blocked(start) || grid.blocked(goal)) return std::nullopt;
  // Repairs search from an agent's cell to a waypoint a few cells away: keeping only the cells
  // reached, instead of arrays the size of the map, saves clearing 40,000 cells on warehouse for
  // a search that touches fifty.
  struct Node {
    int g = kUnreachable;
    int parent = -1;
    bool closed = false;
  };
  std::unordered_map<int, Node> nodes;
  nodes.reserve(256);
  std::vector<Entry> open;

  const int startIndex = grid.index(start);
  const int goalIndex = grid.index(goal);
  nodes[startIndex].g = 0;
  open.push_back({manhattan(start, goal), 0, startIndex});
  while (!open.empty()) {
    std::pop_heap(open.begin(), open.end(), expandsLater<int>);
    const Entry top = open.back();
    open.pop_back();
    // Improved cells are pushed again rather than re-keyed; the outdated copies are dropped here.
    Node& node = nodes[top.cell];
    if (node.closed || top.g != node.g) continue;
    node.closed = true;
    if (top.cell == goalIndex) break;
    const Cell c = grid.cellOf(top.cell);
    for (const Cell& o : kFourNeighbourOffsets) {
      const Cell nb{c.x + o.x, c.y + o.y};
      if (grid.blocked(nb)) continue;
      const int ni = grid.index(nb);
      const int ng = top.g + 1;
      Node& next = nodes[ni];
      if (next.closed || (next.g != kUnreachable && next.g <= ng)) continue;
      next.g = ng;
      next.parent = top.cell;
      open.push_back({ng + manhattan(nb, goal), ng, ni});
      std::push_heap(open.begin(), open.end(), expandsLater<int>);
    }
  }
  const auto reached = nodes.find(goalIndex);
  if (reached == nodes.end() || !reached->second.closed) return std::nullopt;

  std::vector<Cell> path;
  path.reserve(static_cast<std::size_t>(reached->second.g) + 1);
  for (int i = goalIndex; i != -1; i = nodes[i].parent) path.push_back(grid.cellOf(i));
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace corca
