#include "common/kinematics/closest_approach.h"

#include <algorithm>
#include <cmath>

namespace corca {

Approach closestApproach(const Vec2& a0, const Vec2& a1, const Vec2& b0, const Vec2& b1,
                         double span) {
  // The offset between the centres is r0 + s d for s in [0, 1].
  const Vec2 r0 = a0 - b0;
  const Vec2 d = (a1 - a0) - (b1 - b0);
  const double dd = d.squaredNorm();
  const double s = dd > 0.0 ? std::clamp(-r0.dot(d) / dd, 0.0, 1.0) : 0.0;
  return Approach{(r0 + s * d).norm(), s * span};
}

std::optional<double> firstCloserThan(const Vec2& a0, const Vec2& a1, const Vec2& b0,
                                      const Vec2& b1, double span, double reach) {
  const Vec2 r0 = a0 - b0;
  const double reachSq = reach * reach;
  if (r0.squaredNorm() < reachSq) return 0.0;
  const Vec2 d = (a1 - a0) - (b1 - b0);
  // |r0 + s d|^2 = reach^2: dd s^2 + 2 rd s + (r0r0 - reach^2) = 0, first root in [0, 1].
  const double dd = d.squaredNorm();
  const double rd = r0.dot(d);
  if (dd == 0.0 || rd >= 0.0) return std::nullopt;
  const double c = r0.squaredNorm() - reachSq;
  const double disc = rd * rd - dd * c;
  if (disc <= 0.0) return std::nullopt;  // at most touching
  // The smaller root, written to keep its precision: c / (-rd + sqrt(disc)).
  const double s = c / (-rd + std::sqrt(disc));
  if (s > 1.0) return std::nullopt;
  return s * span;
}

std::vector<Cell> blockedCellsSwept(const Grid& grid, const Vec2& p0, const Vec2& p1,
                                    double radius) {
  std::vector<Cell> cells;
  const Vec2 lo = p0.cwiseMin(p1) - Vec2(radius, radius);
  const Vec2 hi = p0.cwiseMax(p1) + Vec2(radius, radius);
  const Cell from = grid.cellAt(lo);
  const Cell to = grid.cellAt(hi);
  const double rSq = radius * radius;
  for (int y = from.y; y <= to.y; ++y) {
    for (int x = from.x; x <= to.x; ++x) {
      const Cell c{x, y};
      if (!grid.blocked(c)) continue;
      if (distSqSegmentBox(p0, p1, grid.cellMin(c), grid.cellMax(c)) < rSq) cells.push_back(c);
    }
  }
  return cells;
}

}  // namespace corca
