#include "common/mapf/path_shape.h"

#include <algorithm>
#include <cmath>

#include "common/planning/theta_star.h"

namespace corca::mapf {

std::vector<std::vector<Vec2>> anyAngleShapes(const Grid& grid, const std::vector<Cell>& starts,
                                              const std::vector<Cell>& goals, double radius) {
  std::vector<std::vector<Vec2>> shapes(starts.size());
  for (std::size_t i = 0; i < starts.size() && i < goals.size(); ++i) {
    auto path = thetaStarPath(grid, grid.centre(starts[i]), grid.centre(goals[i]), radius,
                              SightTests::kLazy);
    if (path) shapes[i] = std::move(*path);
  }
  return shapes;
}

double offsetFromShape(std::span<const Vec2> shape, const Vec2& p) {
  if (shape.empty()) return 0.0;
  double best = absSq(p - shape.front());
  for (std::size_t k = 1; k < shape.size(); ++k) {
    best = std::min(best, distSqPointSegment(shape[k - 1], shape[k], p));
  }
  return std::sqrt(best);
}

}  // namespace corca::mapf
