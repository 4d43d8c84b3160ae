// Tiny inline maps for unit tests: '@' is blocked, anything else is free.
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "common/config/params.h"
#include "common/map/grid.h"

namespace corca::test {

// The shared benchmark data of the repository (data/maps, data/scens).
inline const std::string kDataDir = std::string(CORCA_SOURCE_DIR) + "/data/";

// The grid indices of `cells`.
inline std::vector<int> cellIds(const Grid& grid, const std::vector<Cell>& cells) {
  std::vector<int> out;
  for (const Cell& c : cells) out.push_back(grid.index(c));
  return out;
}

// The paper's parameters with C-ORCA* switched on.
inline Params corcaParams() {
  Params p;
  p.algorithm = Algorithm::kCorca;
  return p;
}

inline Grid gridFromRows(const std::vector<std::string>& rows, double cellSize = 1.0) {
  const int height = static_cast<int>(rows.size());
  const int width = height == 0 ? 0 : static_cast<int>(rows.front().size());
  std::vector<std::uint8_t> blocked;
  blocked.reserve(static_cast<std::size_t>(width) * height);
  for (const std::string& row : rows) {
    for (char ch : row) blocked.push_back(ch == '@' ? 1 : 0);
  }
  return Grid(width, height, std::move(blocked), cellSize);
}

// A w x h grid with no obstacle.
inline Grid openGrid(int w, int h) {
  return gridFromRows(std::vector<std::string>(static_cast<std::size_t>(h),
                                               std::string(static_cast<std::size_t>(w), '.')));
}

// Each cell blocked with probability `density`; seeded, so every run sees the same maps.
inline Grid randomGrid(std::mt19937& rng, int width, int height, double density,
                       double cellSize = 1.0) {
  std::bernoulli_distribution isBlocked(density);
  std::vector<std::uint8_t> blocked(static_cast<std::size_t>(width) * height);
  for (auto& b : blocked) b = isBlocked(rng) ? 1 : 0;
  return Grid(width, height, std::move(blocked), cellSize);
}

// Two rooms joined by a one-cell-wide corridor eight cells long.
inline Grid twoRooms() {
  return gridFromRows({
      "@@@@@@@@@@@@@@@@@@@",
      "@.....@@@@@@@.....@",
      "@.....@@@@@@@.....@",
      "@.................@",
      "@.....@@@@@@@.....@",
      "@.....@@@@@@@.....@",
      "@@@@@@@@@@@@@@@@@@@",
  });
}

// Two 3 x 5 rooms joined by a one-cell opening at (4, 3).
inline Grid twoRoomsWithADoor() {
  return gridFromRows({
      "@@@@@@@@@",
      "@...@...@",
      "@...@...@",
      "@.......@",
      "@...@...@",
      "@...@...@",
      "@@@@@@@@@",
  });
}

}  // namespace corca::test
