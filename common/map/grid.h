// The occupancy grid of the paper's Problem Statement: cells are free or blocked.
//
// Coordinate convention (used everywhere in corca): cell (x, y) is column x counted from the
// left and row y counted from the top, as in MovingAI files. The continuous frame has its
// origin at the top-left corner of cell (0, 0), x to the right and y downwards, in metres;
// cell (x, y) covers [x*s, (x+1)*s) x [y*s, (y+1)*s) for cell size s, and its centre is
// ((x+0.5)*s, (y+0.5)*s). Everything outside the map counts as blocked.
#pragma once

#include <compare>
#include <cstdint>
#include <string>
#include <vector>

#include "common/geometry/vec2.h"

namespace corca {

struct Cell {
  int x = 0;
  int y = 0;
  auto operator<=>(const Cell&) const = default;
};

class Grid {
 public:
  Grid() = default;
  // blocked has width*height entries in row-major order (row y, then column x); non-zero = blocked.
  Grid(int width, int height, std::vector<std::uint8_t> blocked, double cellSize = 1.0);

  int width() const { return width_; }
  int height() const { return height_; }
  double cellSize() const { return cellSize_; }
  int cellCount() const { return width_ * height_; }

  bool inBounds(Cell c) const { return c.x >= 0 && c.y >= 0 && c.x < width_ && c.y < height_; }
  bool blocked(Cell c) const { return !inBounds(c) || blocked_[index(c)] != 0; }
  bool free(Cell c) const { return !blocked(c); }

  int index(Cell c) const { return c.y * width_ + c.x; }
  Cell cellOf(int index) const { return Cell{index % width_, index / width_}; }

  Vec2 centre(Cell c) const { return Vec2((c.x + 0.5) * cellSize_, (c.y + 0.5) * cellSize_); }
  // The cell containing point p (may be out of bounds). Inline: every agent asks for its cell
  // several times a step.
  Cell cellAt(const Vec2& p) const {
    return Cell{floorToInt(p.x() / cellSize_), floorToInt(p.y() / cellSize_)};
  }
  // Lower and upper corner of a cell's square in metres.
  Vec2 cellMin(Cell c) const { return Vec2(c.x * cellSize_, c.y * cellSize_); }
  Vec2 cellMax(Cell c) const { return Vec2((c.x + 1) * cellSize_, (c.y + 1) * cellSize_); }

  // Number of free 4-neighbours: the vertex degree of the paper's Corridor Detection.
  int degree(Cell c) const;

 private:
  int width_ = 0;
  int height_ = 0;
  double cellSize_ = 1.0;
  std::vector<std::uint8_t> blocked_;
};

// "(x, y)", for messages.
std::string toString(Cell c);

// 4-connected neighbours in a fixed order (right, down, left, up) so searches are deterministic.
inline constexpr Cell kFourNeighbourOffsets[4] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};

}  // namespace corca
