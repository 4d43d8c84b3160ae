#include "common/kinematics/trackable_velocities.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

namespace corca {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kQuarterTurn = 0.5 * std::numbers::pi;
// A turn counts as settled once the angle left and the turn rate are both below this; what is
// left of it adds at most kSettledTail to the turn cost.
constexpr double kSettled = 1e-5;
constexpr double kSettledTail = 1e-4;
constexpr double kLongestTurn = 10.0;  // s
// The polygon is built with a bound this much below eps and checked against eps itself.
constexpr double kBuildSlack = 1e-3;
constexpr int kShrinkRounds = 12;
constexpr double kShrinkFactor = 0.85;

double gap(double angleLeft) {
  return 2.0 * std::sin(0.5 * std::abs(angleLeft));
}

// Advances the angle left over `span` s while the turn rate goes linearly from w0 to w1, adding
// the integral of gap() to `cost` (Simpson's rule; the angle is a parabola in time).
void turnFor(double span, double w0, double w1, double& angleLeft, double& cost) {
  if (span <= 0.0) return;
  const auto at = [&](double t) { return angleLeft - w0 * t - 0.5 * (w1 - w0) * t * t / span; };
  const double mid = at(0.5 * span);
  const double end = at(span);
  cost += span / 6.0 * (gap(angleLeft) + 4.0 * gap(mid) + gap(end));
  angleLeft = end;
}

// The ramp term of the bound: the speed going from v0 to s at maxAccel, `delay` late.
double rampLag(const TrackerConfig& c, double v0, double s) {
  const double d = std::abs(s - v0);
  return d * d / (2.0 * c.limits.maxAccel) + d * c.delay;
}

double speedBound(const TrackerConfig& c, double v0, double s, double cost) {
  const double turning = s == 0.0 ? 0.0 : std::abs(s) * cost;
  return rampLag(c, v0, s) + turning;
}

// The bound as a function of s is convex and quadratic between its kinks at 0 and v0. Calls
// `region(lo, hi, sDelta, sS)` for each of the three pieces with the signs of s - v0 and s.
template <typename F>
void forEachPiece(double v0, F region) {
  const double b1 = std::min(0.0, v0);
  const double b2 = std::max(0.0, v0);
  const std::array<std::pair<double, double>, 3> pieces = {{{-kInf, b1}, {b1, b2}, {b2, kInf}}};
  for (const auto& [lo, hi] : pieces) {
    if (lo > hi) continue;
    const double probe = std::isinf(lo) ? hi - 1.0 : (std::isinf(hi) ? lo + 1.0 : 0.5 * (lo + hi));
    const double sDelta = probe >= v0 ? 1.0 : -1.0;
    const double sS = probe >= 0.0 ? 1.0 : -1.0;
    region(lo, hi, sDelta, sS);
  }
}

// Speeds s with speedBound(v0, s, cost) <= limit, within maxSpeed.
SpeedRange speedsWithin(const TrackerConfig& c, double v0, double cost, double limit) {
  const double vMax = c.limits.maxSpeed;
  SpeedRange range;
  if (std::isinf(cost)) {
    // Only standing still along the axis avoids the turn's error.
    if (rampLag(c, v0, 0.0) <= limit) range = {0.0, 0.0};
    return range;
  }
  const double a = 1.0 / (2.0 * c.limits.maxAccel);
  forEachPiece(v0, [&](double lo, double hi, double sDelta, double sS) {
    // a s^2 + b s + k <= 0 on this piece.
    const double b = -2.0 * a * v0 + sDelta * c.delay + sS * cost;
    const double k = a * v0 * v0 - sDelta * v0 * c.delay - limit;
    const double disc = b * b - 4.0 * a * k;
    if (disc < 0.0) return;
    const double root = std::sqrt(disc);
    const double from = std::max({lo, (-b - root) / (2.0 * a), -vMax});
    const double to = std::min({hi, (-b + root) / (2.0 * a), vMax});
    if (from > to) return;
    if (range.empty()) {
      range = {from, to};
    } else {
      range.lo = std::min(range.lo, from);
      range.hi = std::max(range.hi, to);
    }
  });
  return range;
}

// The speed along the axis with the smallest bound, and that bound.
std::pair<double, double> bestSpeed(const TrackerConfig& c, double v0, double cost) {
  const double vMax = c.limits.maxSpeed;
  if (std::isinf(cost)) return {0.0, rampLag(c, v0, 0.0)};
  std::pair<double, double> best{0.0, speedBound(c, v0, 0.0, cost)};
  const auto consider = [&](double s) {
    s = std::clamp(s, -vMax, vMax);
    const double f = speedBound(c, v0, s, cost);
    if (f < best.second) best = {s, f};
  };
  consider(v0);
  const double a = 1.0 / (2.0 * c.limits.maxAccel);
  forEachPiece(v0, [&](double lo, double hi, double sDelta, double sS) {
    const double b = -2.0 * a * v0 + sDelta * c.delay + sS * cost;
    consider(std::clamp(-b / (2.0 * a), lo, hi));
  });
  return best;
}

Vec2 rotated(const Vec2& v, double angle) {
  const double ca = std::cos(angle);
  const double sa = std::sin(angle);
  return Vec2(ca * v.x() - sa * v.y(), sa * v.x() + ca * v.y());
}

// Andrew's monotone chain: the convex hull, counter-clockwise, without collinear points.
std::vector<Vec2> convexHull(std::vector<Vec2> points) {
  std::sort(points.begin(), points.end(), [](const Vec2& p, const Vec2& q) {
    return p.x() < q.x() || (p.x() == q.x() && p.y() < q.y());
  });
  if (points.size() < 3) return points;
  std::vector<Vec2> hull(2 * points.size());
  std::size_t k = 0;
  const auto turnsLeft = [&](const Vec2& o, const Vec2& p, const Vec2& q) {
    return det(p - o, q - o) > 1e-12;
  };
  for (const Vec2& p : points) {
    while (k >= 2 && !turnsLeft(hull[k - 2], hull[k - 1], p)) --k;
    hull[k++] = p;
  }
  const std::size_t lower = k + 1;
  for (std::size_t i = points.size() - 1; i-- > 0;) {
    while (k >= lower && !turnsLeft(hull[k - 2], hull[k - 1], points[i])) --k;
    hull[k++] = points[i];
  }
  hull.resize(k - 1);
  return hull;
}

std::vector<HalfPlane> edgesOf(const std::vector<Vec2>& polygon) {
  std::vector<HalfPlane> lines;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Vec2& p = polygon[i];
    const Vec2& q = polygon[(i + 1) % polygon.size()];
    lines.push_back(HalfPlane{p, (q - p).normalized()});
  }
  return lines;
}

TrackableSet holonomicSet(const TrackerConfig& c, double heading, const BaseCommand& current) {
  TrackableSet set;
  set.best = worldVelocity(current, heading);
  // The largest change the ramp term keeps within eps, and at most one cycle's worth.
  const double a = 1.0 / (2.0 * c.limits.maxAccel);
  const double withinEps =
      (-c.delay + std::sqrt(c.delay * c.delay + 4.0 * a * c.trackingError)) / (2.0 * a);
  const double reach = std::min(c.limits.maxAccel * c.cycle, withinEps);
  constexpr int kCorners = 12;
  for (int i = 0; i < kCorners; ++i) {
    const double angle = 2.0 * std::numbers::pi * i / kCorners;
    set.polygon.push_back(set.best + reach * Vec2(std::cos(angle), std::sin(angle)));
  }
  set.halfPlanes = edgesOf(set.polygon);
  return set;
}

// Marks the corners of every edge of `polygon` (base frame) with a point at which the bound
// exceeds eps; returns whether there was one. Edges found to hold are remembered in `held`: the
// hull keeps most of them from one round to the next.
bool failingEdges(const TrackerConfig& c, const std::vector<Vec2>& polygon,
                  const BaseCommand& current, std::vector<std::pair<Vec2, Vec2>>& held,
                  std::vector<bool>& pull) {
  bool any = false;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const std::size_t j = (i + 1) % polygon.size();
    const Vec2& p = polygon[i];
    const Vec2& q = polygon[j];
    const auto known = [&](const std::pair<Vec2, Vec2>& e) {
      return e.first == p && e.second == q;
    };
    if (std::any_of(held.begin(), held.end(), known)) continue;
    bool holds = true;
    for (const double t : {0.0, 0.5}) {
      if (trackingErrorBound(c, p + t * (q - p), 0.0, current) > c.trackingError) {
        holds = false;
        break;
      }
    }
    if (holds) {
      held.emplace_back(p, q);
    } else {
      pull[i] = pull[j] = any = true;
    }
  }
  return any;
}

TrackableSet differentialSet(const TrackerConfig& c, double heading, const BaseCommand& current,
                             int directions) {
  TrackableSet set;
  const double limit = c.trackingError - kBuildSlack;
  std::vector<Vec2> ends;  // base frame
  Vec2 best = Vec2::Zero();
  double bestBound = kInf;
  directions = std::max(directions, 3);
  for (int i = 0; i < directions; ++i) {
    // Denser near the heading, where the speed ranges change fastest with the angle.
    const double t = -1.0 + 2.0 * i / (directions - 1);
    const double axis = kQuarterTurn * t * std::abs(t);
    const double cost = turnCost(c, axis, current.omega);
    const Vec2 along(std::cos(axis), std::sin(axis));
    const auto [s, f] = bestSpeed(c, current.vx, cost);
    if (f < bestBound) {
      bestBound = f;
      best = s * along;
    }
    const SpeedRange range = speedsWithin(c, current.vx, cost, limit);
    if (range.empty()) continue;
    ends.push_back(range.lo * along);
    ends.push_back(range.hi * along);
  }
  set.best = rotated(best, heading);
  if (bestBound > limit) return set;
  ends.push_back(best);
  std::vector<Vec2> hull = convexHull(ends);
  if (hull.size() < 3) return set;
  std::vector<std::pair<Vec2, Vec2>> held;
  for (int round = 0; round < kShrinkRounds; ++round) {
    std::vector<bool> pull(hull.size(), false);
    if (!failingEdges(c, hull, current, held, pull)) {
      for (const Vec2& p : hull) set.polygon.push_back(rotated(p, heading));
      set.halfPlanes = edgesOf(set.polygon);
      return set;
    }
    // Pull in the corners of the edges that leave the set, and take the hull again: the
    // polygon stays convex and keeps its reach where it already fits.
    for (std::size_t i = 0; i < hull.size(); ++i)
      if (pull[i]) hull[i] = best + kShrinkFactor * (hull[i] - best);
    hull.push_back(best);
    hull = convexHull(std::move(hull));
    if (hull.size() < 3) return set;
  }
  return set;
}

}  // namespace

double turnCost(const TrackerConfig& config, double axisError, double omega) {
  const BaseLimits& l = config.limits;
  const double cycle = config.cycle;
  const double delay = config.delay;
  // The base's turn rate over the stretch from one command taking effect to the next (`cycle`
  // long, starting `delay` after the command was given): a ramp from the previous command at
  // the angular acceleration limit, then the command held. The tracker steps commands by at
  // most maxAngularAccel x cycle, so every ramp ends within its stretch.
  double from = std::clamp(omega, -l.maxAngularSpeed, l.maxAngularSpeed);
  double to = from;
  double ramp = 0.0;
  double left = axisError;
  double cost = 0.0;
  const auto advance = [&](double t0, double t1) {
    const auto rateAt = [&](double t) { return t >= ramp ? to : from + (to - from) * t / ramp; };
    if (t0 < ramp) {
      const double end = std::min(t1, ramp);
      turnFor(end - t0, rateAt(t0), rateAt(end), left, cost);
    }
    if (t1 > ramp) {
      const double begin = std::max(t0, ramp);
      turnFor(t1 - begin, to, to, left, cost);
    }
  };
  const int cycles = static_cast<int>(std::ceil(kLongestTurn / cycle));
  for (int k = 0; k < cycles; ++k) {
    // `left` is the angle left when the command of cycle k is given.
    if (std::abs(left) > kQuarterTurn) return kInf;
    if (std::abs(left) < kSettled && std::abs(to) < kSettled && std::abs(from) < kSettled)
      return cost + kSettledTail;
    const double next =
        std::clamp(stepTowards(to, turnTarget(config, left), l.maxAngularAccel * cycle),
                   -l.maxAngularSpeed, l.maxAngularSpeed);
    advance(cycle - delay, cycle);  // the previous stretch, until this command takes effect
    from = to;
    to = next;
    ramp = std::abs(to - from) / l.maxAngularAccel;
    advance(0.0, cycle - delay);  // until the next command is given
  }
  return kInf;
}

SpeedRange trackableSpeeds(const TrackerConfig& config, double axisError,
                           const BaseCommand& current) {
  return speedsWithin(config, current.vx, turnCost(config, axisError, current.omega),
                      config.trackingError);
}

double trackingErrorBound(const TrackerConfig& config, const Vec2& desired, double heading,
                          const BaseCommand& current) {
  const double speed = desired.norm();
  if (!(speed <= config.limits.maxSpeed)) return kInf;
  if (config.kind == BaseKind::kHolonomic) {
    const double change = (desired - worldVelocity(current, heading)).norm();
    return change * change / (2.0 * config.limits.maxAccel) + change * config.delay;
  }
  if (speed <= kNoDirectionSpeed) return rampLag(config, current.vx, 0.0);
  const AxisAlignment a = alignAxis(desired, heading);
  return speedBound(config, current.vx, a.sign * speed,
                    turnCost(config, a.axisError, current.omega));
}

TrackableSet trackableSet(const TrackerConfig& config, double heading, const BaseCommand& current,
                          int directions) {
  const BaseCommand now = clampToSpeeds(config.kind, config.limits, current);
  return config.kind == BaseKind::kHolonomic ? holonomicSet(config, heading, now)
                                             : differentialSet(config, heading, now, directions);
}

}  // namespace corca
