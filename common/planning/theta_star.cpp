#include "common/planning/theta_star.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "common/planning/line_of_sight.h"
#include "common/planning/open_list.h"

namespace corca {
namespace {

using Entry = OpenEntry<double>;

// Orthogonal moves first, in the grid's fixed order, then the diagonals.
constexpr Cell kEightNeighbourOffsets[8] = {{1, 0}, {0, 1},  {-1, 0},  {0, -1},
                                            {1, 1}, {-1, 1}, {-1, -1}, {1, -1}};

// Centre-to-centre distance from cell offsets; sqrt is correctly rounded, unlike hypot, so the
// costs are identical on every platform.
double centreDistance(Cell a, Cell b, double cellSize) {
  const double dx = a.x - b.x;
  const double dy = a.y - b.y;
  return std::sqrt(dx * dx + dy * dy) * cellSize;
}

}  // namespace

std::optional<std::vector<Vec2>> thetaStarPath(const Grid& grid, const Vec2& start,
                                               const Vec2& goal, double radius, SightTests tests) {
  const bool lazy = tests == SightTests::kLazy;
  const Cell startCell = grid.cellAt(start);
  const Cell goalCell = grid.cellAt(goal);
  if (grid.blocked(startCell) || grid.blocked(goalCell)) return std::nullopt;
  if (startCell == goalCell) return std::vector<Vec2>{start, goal};

  const double s = grid.cellSize();
  const std::size_t n = static_cast<std::size_t>(grid.cellCount());
  std::vector<double> g(n, std::numeric_limits<double>::infinity());
  std::vector<int> parent(n, -1);
  std::vector<std::uint8_t> closed(n, 0);
  std::vector<Entry> open;

  const int startIndex = grid.index(startCell);
  const int goalIndex = grid.index(goalCell);
  g[startIndex] = 0.0;
  parent[startIndex] = startIndex;
  open.push_back({centreDistance(startCell, goalCell, s), 0.0, startIndex});

  const auto visible = [&](Cell a, Cell b) {
    return lineOfSight(grid, grid.centre(a), grid.centre(b), radius);
  };
  const auto relax = [&](int cell, int via, double cost) {
    if (!(cost < g[cell])) return;
    g[cell] = cost;
    parent[cell] = via;
    open.push_back({cost + centreDistance(grid.cellOf(cell), goalCell, s), cost, cell});
    std::push_heap(open.begin(), open.end(), expandsLater<double>);
  };

  while (!open.empty()) {
    std::pop_heap(open.begin(), open.end(), expandsLater<double>);
    const Entry top = open.back();
    open.pop_back();
    // Improved cells are pushed again rather than re-keyed; the outdated copies are dropped here.
    if (closed[top.cell] != 0 || top.g != g[top.cell]) continue;

    const Cell c = grid.cellOf(top.cell);
    // The 8-connected moves out of c that cut no corner.
    const auto stepFrom = [&](const Cell& o, Cell& nb) {
      nb = Cell{c.x + o.x, c.y + o.y};
      if (grid.blocked(nb)) return false;
      return o.x == 0 || o.y == 0 ||
             (!grid.blocked(Cell{c.x + o.x, c.y}) && !grid.blocked(Cell{c.x, c.y + o.y}));
    };
    if (lazy && top.cell != startIndex && !visible(grid.cellOf(parent[top.cell]), c)) {
      double best = std::numeric_limits<double>::infinity();
      int via = -1;
      Cell nb;
      for (const Cell& o : kEightNeighbourOffsets) {
        if (!stepFrom(o, nb) || closed[grid.index(nb)] == 0) continue;
        const double cost = g[grid.index(nb)] + centreDistance(nb, c, s);
        if (cost < best && visible(nb, c)) {
          best = cost;
          via = grid.index(nb);
        }
      }
      if (via == -1) {
        // Only with a radius above half a cell: no expanded neighbour reaches c after all, so c
        // waits to be reached again.
        g[top.cell] = std::numeric_limits<double>::infinity();
        continue;
      }
      g[top.cell] = best;
      parent[top.cell] = via;
    }
    closed[top.cell] = 1;
    if (top.cell == goalIndex) break;

    const int up = parent[top.cell];
    const Cell upCell = grid.cellOf(up);
    Cell nb;
    for (const Cell& o : kEightNeighbourOffsets) {
      if (!stepFrom(o, nb)) continue;
      const int ni = grid.index(nb);
      if (closed[ni] != 0) continue;
      // Lazy: the shortcut is assumed here and tested when nb is expanded.
      if (lazy || visible(upCell, nb)) {
        relax(ni, up, g[up] + centreDistance(upCell, nb, s));
      } else if (up != top.cell && visible(c, nb)) {
        // The grid move itself is checked too (at the start it just was): with a radius above
        // half a cell even an orthogonal step can graze a wall, and every leg must be visible.
        relax(ni, top.cell, top.g + centreDistance(c, nb, s));
      }
    }
  }
  if (closed[goalIndex] == 0) return std::nullopt;

  std::vector<int> cells;
  for (int i = goalIndex; i != startIndex; i = parent[i]) cells.push_back(i);
  std::vector<Vec2> waypoints;
  waypoints.reserve(cells.size() + 1);
  waypoints.push_back(start);
  for (auto it = cells.rbegin(); it != cells.rend(); ++it) {
    waypoints.push_back(grid.centre(grid.cellOf(*it)));
  }
  waypoints.back() = goal;
  return waypoints;
}

}  // namespace corca
