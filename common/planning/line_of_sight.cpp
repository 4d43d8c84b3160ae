#include "common/planning/line_of_sight.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace corca {
namespace {

// Candidate ranges are widened by this many cells so that rounding in the range arithmetic can
// never drop a cell that the exact distance test would reject; it rarely adds a cell.
constexpr double kRangePad = 1e-9;

}  // namespace

bool lineOfSight(const Grid& grid, const Vec2& from, const Vec2& to, double radius) {
  if (!std::isfinite(from.x()) || !std::isfinite(from.y()) || !std::isfinite(to.x()) ||
      !std::isfinite(to.y()) || std::isnan(radius)) {
    return false;
  }
  const double r = radius > 0.0 ? radius : 0.0;
  const double rSq = r * r;
  // With a zero radius "distance >= radius" would accept everything, so a zero-width body is
  // judged conservatively instead: touching a blocked square, even on its edge, blocks.
  const auto hits = [&](double distSq) { return r > 0.0 ? distSq < rSq : distSq <= 0.0; };

  const double s = grid.cellSize();
  const double mapW = grid.width() * s;
  const double mapH = grid.height() * s;
  // The distance from a segment inside a convex region to the region's complement is smallest at
  // an endpoint, so the endpoints alone decide the outside-the-map part exactly. Passing it also
  // puts the whole capsule inside the map, which keeps the candidate ranges below in bounds.
  for (const Vec2* p : {&from, &to}) {
    const double margin = std::min({p->x(), mapW - p->x(), p->y(), mapH - p->y()});
    if (r > 0.0 ? !(margin >= r) : !(margin > 0.0)) return false;
  }

  // Sweep strips across the segment's major axis: each strip then meets at most about
  // (s + 4r) / s cells along the minor axis, so the work is linear in length and radius.
  const bool transposed = std::abs(to.y() - from.y()) > std::abs(to.x() - from.x());
  const double au = transposed ? from.y() : from.x();
  const double av = transposed ? from.x() : from.y();
  const double bu = transposed ? to.y() : to.x();
  const double bv = transposed ? to.x() : to.y();
  const int stripCount = transposed ? grid.height() : grid.width();
  const int rowCount = transposed ? grid.width() : grid.height();
  const double du = bu - au;
  const double dv = bv - av;

  // Multiplying by reciprocals moves the candidate ranges by rounding errors far below
  // kRangePad, and the exact distance test below decides.
  const double perCell = 1.0 / s;
  // A segment this short across strips is bounded by its own minor range (always valid).
  const bool acrossStrips = std::abs(du) > 1e-12;
  const double perDu = acrossStrips ? 1.0 / du : 0.0;
  const int firstStrip = std::max(0, floorToInt((std::min(au, bu) - r) * perCell - kRangePad));
  const int lastStrip =
      std::min(stripCount - 1, floorToInt((std::max(au, bu) + r) * perCell + kRangePad));
  for (int i = firstStrip; i <= lastStrip; ++i) {
    // A point of strip i within r of the segment is within r of a segment point whose major
    // coordinate lies in the strip widened by r on both sides; bound the minor range from those.
    double vMin = std::min(av, bv);
    double vMax = std::max(av, bv);
    if (acrossStrips) {
      double t0 = (i * s - r - au) * perDu;
      double t1 = ((i + 1) * s + r - au) * perDu;
      if (t0 > t1) std::swap(t0, t1);
      t0 = std::clamp(t0, 0.0, 1.0);
      t1 = std::clamp(t1, 0.0, 1.0);
      const double v0 = av + t0 * dv;
      const double v1 = av + t1 * dv;
      vMin = std::min(v0, v1);
      vMax = std::max(v0, v1);
    }
    const int firstRow = std::max(0, floorToInt((vMin - r) * perCell - kRangePad));
    const int lastRow = std::min(rowCount - 1, floorToInt((vMax + r) * perCell + kRangePad));
    for (int j = firstRow; j <= lastRow; ++j) {
      const Cell c = transposed ? Cell{j, i} : Cell{i, j};
      if (grid.blocked(c) && hits(distSqSegmentBox(from, to, grid.cellMin(c), grid.cellMax(c)))) {
        return false;
      }
    }
  }
  return true;
}

}  // namespace corca
