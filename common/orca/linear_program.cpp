#include "common/orca/linear_program.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace corca {
namespace {

constexpr double kEpsilon = 1e-9;

// Optimises along line `lineNo`, constrained by the lines before it and the disc.
bool linearProgram1(const std::vector<HalfPlane>& lines, std::size_t lineNo, double radius,
                    const Vec2& optVelocity, bool directionOpt, Vec2& result) {
  const HalfPlane& line = lines[lineNo];
  const double dotProduct = line.point.dot(line.direction);
  const double discriminant = dotProduct * dotProduct + radius * radius - absSq(line.point);
  if (discriminant < 0.0) return false;  // the disc misses the line entirely

  const double sqrtDiscriminant = std::sqrt(discriminant);
  double tLeft = -dotProduct - sqrtDiscriminant;
  double tRight = -dotProduct + sqrtDiscriminant;

  for (std::size_t i = 0; i < lineNo; ++i) {
    const double denominator = det(line.direction, lines[i].direction);
    const double numerator = det(lines[i].direction, line.point - lines[i].point);
    if (std::fabs(denominator) <= kEpsilon) {
      if (numerator < 0.0) return false;  // parallel and entirely outside
      continue;
    }
    const double t = numerator / denominator;
    if (denominator >= 0.0) {
      tRight = std::min(tRight, t);
    } else {
      tLeft = std::max(tLeft, t);
    }
    if (tLeft > tRight) return false;
  }

  if (directionOpt) {
    result = line.point + (optVelocity.dot(line.direction) > 0.0 ? tRight : tLeft) * line.direction;
  } else {
    const double t = std::clamp(line.direction.dot(optVelocity - line.point), tLeft, tRight);
    result = line.point + t * line.direction;
  }
  return true;
}

// Minimises the largest violation of lines[beginLine..] while keeping the obstacle lines.
void linearProgram3(const std::vector<HalfPlane>& lines, std::size_t obstacleLines,
                    std::size_t beginLine, double radius, Vec2& result,
                    std::vector<HalfPlane>& projected) {
  double distance = 0.0;
  for (std::size_t i = beginLine; i < lines.size(); ++i) {
    if (det(lines[i].direction, lines[i].point - result) <= distance) continue;

    projected.assign(lines.begin(), lines.begin() + static_cast<std::ptrdiff_t>(obstacleLines));
    for (std::size_t j = obstacleLines; j < i; ++j) {
      HalfPlane line;
      const double determinant = det(lines[i].direction, lines[j].direction);
      if (std::fabs(determinant) <= kEpsilon) {
        if (lines[i].direction.dot(lines[j].direction) > 0.0) continue;  // same direction
        line.point = 0.5 * (lines[i].point + lines[j].point);
      } else {
        line.point = lines[i].point +
                     (det(lines[j].direction, lines[i].point - lines[j].point) / determinant) *
                         lines[i].direction;
      }
      line.direction = (lines[j].direction - lines[i].direction).normalized();
      projected.push_back(line);
    }

    const Vec2 previous = result;
    const Vec2 towards(-lines[i].direction.y(), lines[i].direction.x());
    if (linearProgram2(projected, radius, towards, true, result) < projected.size()) {
      // Only floating-point error gets here: the projected program is feasible by construction.
      result = previous;
    }
    distance = det(lines[i].direction, lines[i].point - result);
  }
}

}  // namespace

std::size_t linearProgram2(const std::vector<HalfPlane>& lines, double radius,
                           const Vec2& optVelocity, bool directionOpt, Vec2& result) {
  if (directionOpt) {
    result = optVelocity * radius;
  } else if (absSq(optVelocity) > radius * radius) {
    result = optVelocity.normalized() * radius;
  } else {
    result = optVelocity;
  }
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (det(lines[i].direction, lines[i].point - result) > 0.0) {
      const Vec2 previous = result;
      if (!linearProgram1(lines, i, radius, optVelocity, directionOpt, result)) {
        result = previous;
        return i;
      }
    }
  }
  return lines.size();
}

Vec2 solveVelocity(const std::vector<HalfPlane>& lines, std::size_t obstacleLines, double maxSpeed,
                   const Vec2& preferred, std::vector<HalfPlane>& scratch) {
  Vec2 result = Vec2::Zero();
  const std::size_t failed = linearProgram2(lines, maxSpeed, preferred, false, result);
  if (failed >= lines.size()) return result;
  // Walls alone can leave nothing: squeezed into a corner at its margin, an agent gets leg lines
  // of several segments through the origin, whose intersection rounding makes empty. Kept hard,
  // they would fail every projected program and leave the preferred velocity, ignoring every
  // neighbour (a true contact in a dense room). Then no line is hard, and the least violation wins.
  const std::size_t hardLines = failed < obstacleLines ? 0 : obstacleLines;
  linearProgram3(lines, hardLines, failed, maxSpeed, result, scratch);
  return result;
}

}  // namespace corca
