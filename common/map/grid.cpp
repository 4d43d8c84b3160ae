#include "common/map/grid.h"

#include <stdexcept>

namespace corca {

Grid::Grid(int width, int height, std::vector<std::uint8_t> blocked, double cellSize)
    : width_(width), height_(height), cellSize_(cellSize), blocked_(std::move(blocked)) {
  if (width <= 0 || height <= 0 || blocked_.size() != static_cast<std::size_t>(width) * height ||
      !(cellSize > 0.0)) {
    throw std::invalid_argument("Grid: inconsistent dimensions");
  }
}

std::string toString(Cell c) {
  // Appended piecewise: GCC 12 reports a false -Wrestrict on "literal" + std::string chains.
  std::string text = "(";
  text += std::to_string(c.x);
  text += ", ";
  text += std::to_string(c.y);
  text += ")";
  return text;
}

int Grid::degree(Cell c) const {
  int d = 0;
  for (const Cell& o : kFourNeighbourOffsets) d += free(Cell{c.x + o.x, c.y + o.y}) ? 1 : 0;
  return d;
}

}  // namespace corca
