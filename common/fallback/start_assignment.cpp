#include "common/fallback/start_assignment.h"

#include <algorithm>
#include <limits>
#include <map>

namespace corca {
namespace {

// Cost of a cell out of a member's reach: larger than any sum of real distances, so the optimum
// uses one only when no assignment within reach exists.
constexpr double kOutOfReach = 1e9;

}  // namespace

std::vector<int> minCostAssignment(const std::vector<double>& cost, int rows, int columns) {
  // Potentials u (rows) and v (columns), 1-based with a virtual column 0 (the classic scheme).
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> u(static_cast<std::size_t>(rows) + 1, 0.0);
  std::vector<double> v(static_cast<std::size_t>(columns) + 1, 0.0);
  std::vector<int> rowOf(static_cast<std::size_t>(columns) + 1, 0);
  std::vector<int> way(static_cast<std::size_t>(columns) + 1, 0);
  for (int i = 1; i <= rows; ++i) {
    rowOf[0] = i;
    int j0 = 0;
    std::vector<double> minv(static_cast<std::size_t>(columns) + 1, inf);
    std::vector<bool> used(static_cast<std::size_t>(columns) + 1, false);
    do {
      used[static_cast<std::size_t>(j0)] = true;
      const int i0 = rowOf[static_cast<std::size_t>(j0)];
      double delta = inf;
      int j1 = 0;
      for (int j = 1; j <= columns; ++j) {
        if (used[static_cast<std::size_t>(j)]) continue;
        const double cur = cost[static_cast<std::size_t>(i0 - 1) * columns + (j - 1)] -
                           u[static_cast<std::size_t>(i0)] - v[static_cast<std::size_t>(j)];
        if (cur < minv[static_cast<std::size_t>(j)]) {
          minv[static_cast<std::size_t>(j)] = cur;
          way[static_cast<std::size_t>(j)] = j0;
        }
        if (minv[static_cast<std::size_t>(j)] < delta) {
          delta = minv[static_cast<std::size_t>(j)];
          j1 = j;
        }
      }
      for (int j = 0; j <= columns; ++j) {
        if (used[static_cast<std::size_t>(j)]) {
          u[static_cast<std::size_t>(rowOf[static_cast<std::size_t>(j)])] += delta;
          v[static_cast<std::size_t>(j)] -= delta;
        } else {
          minv[static_cast<std::size_t>(j)] -= delta;
        }
      }
      j0 = j1;
    } while (rowOf[static_cast<std::size_t>(j0)] != 0);
    do {
      const int j1 = way[static_cast<std::size_t>(j0)];
      rowOf[static_cast<std::size_t>(j0)] = rowOf[static_cast<std::size_t>(j1)];
      j0 = j1;
    } while (j0 != 0);
  }
  std::vector<int> columnOf(static_cast<std::size_t>(rows), -1);
  for (int j = 1; j <= columns; ++j)
    if (rowOf[static_cast<std::size_t>(j)] > 0)
      columnOf[static_cast<std::size_t>(rowOf[static_cast<std::size_t>(j)] - 1)] = j - 1;
  return columnOf;
}

std::optional<std::vector<Cell>> assignStartCells(const Grid& grid,
                                                  const std::vector<Vec2>& positions) {
  // Candidate cells in index order, so equal inputs give equal matrices.
  std::map<int, int> column;
  for (const Vec2& p : positions) {
    const Cell c = grid.cellAt(p);
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
        if (grid.free({c.x + dx, c.y + dy})) column.emplace(grid.index({c.x + dx, c.y + dy}), 0);
  }
  const int rows = static_cast<int>(positions.size());
  const int columns = static_cast<int>(column.size());
  if (columns < rows) return std::nullopt;
  std::vector<int> cellOfColumn;
  for (auto& [cell, col] : column) {
    col = static_cast<int>(cellOfColumn.size());
    cellOfColumn.push_back(cell);
  }
  std::vector<double> cost(static_cast<std::size_t>(rows) * columns, kOutOfReach);
  for (int r = 0; r < rows; ++r) {
    const Vec2& p = positions[static_cast<std::size_t>(r)];
    const Cell c = grid.cellAt(p);
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const Cell n{c.x + dx, c.y + dy};
        if (!grid.free(n)) continue;
        cost[static_cast<std::size_t>(r) * columns + column.at(grid.index(n))] =
            (grid.centre(n) - p).norm();
      }
    }
  }
  const std::vector<int> chosen = minCostAssignment(cost, rows, columns);
  std::vector<Cell> cells;
  for (int r = 0; r < rows; ++r) {
    const int col = chosen[static_cast<std::size_t>(r)];
    if (col < 0 || cost[static_cast<std::size_t>(r) * columns + col] >= kOutOfReach)
      return std::nullopt;
    cells.push_back(grid.cellOf(cellOfColumn[static_cast<std::size_t>(col)]));
  }
  return cells;
}

}  // namespace corca
