// Planar vectors and the few primitives the ORCA* core needs (paper, Problem Statement:
// agents are discs in a 2-D metric space).
#pragma once

#include <Eigen/Core>
#include <cmath>

namespace corca {

using Vec2 = Eigen::Vector2d;

// floor(v) as an int, for v within int range, without a call into libm: grid cells are looked up
// several times per agent and step.
inline int floorToInt(double v) {
  // A point far off the map (or NaN) must not make the conversion undefined, nor a loop over the
  // cells between two such points endless: clamped to +-2^30 cells, far past any map.
  constexpr double kLimit = 1073741824.0;
  v = v > kLimit ? kLimit : (v > -kLimit ? v : -kLimit);
  const int truncated = static_cast<int>(v);
  return v < truncated ? truncated - 1 : truncated;
}

// Cross product z-component; positive when b lies counter-clockwise of a.
inline double det(const Vec2& a, const Vec2& b) {
  return a.x() * b.y() - a.y() * b.x();
}

inline double absSq(const Vec2& v) {
  return v.squaredNorm();
}

// Squared distance from point p to segment [a, b].
inline double distSqPointSegment(const Vec2& a, const Vec2& b, const Vec2& p) {
  const Vec2 ab = b - a;
  const double lenSq = ab.squaredNorm();
  if (lenSq <= 0.0) return (p - a).squaredNorm();
  double t = (p - a).dot(ab) / lenSq;
  t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
  return (p - (a + t * ab)).squaredNorm();
}

// Squared distance from point p to the axis-aligned box [lo, hi].
inline double distSqPointBox(const Vec2& lo, const Vec2& hi, const Vec2& p) {
  const double dx = p.x() < lo.x() ? lo.x() - p.x() : (p.x() > hi.x() ? p.x() - hi.x() : 0.0);
  const double dy = p.y() < lo.y() ? lo.y() - p.y() : (p.y() > hi.y() ? p.y() - hi.y() : 0.0);
  return dx * dx + dy * dy;
}

// Squared distance between segment [a, b] and the axis-aligned box [lo, hi].
double distSqSegmentBox(const Vec2& a, const Vec2& b, const Vec2& lo, const Vec2& hi);

}  // namespace corca
