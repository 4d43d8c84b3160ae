#include "common/kinematics/velocity_tracker.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace corca {
namespace {

BaseCommand trackHolonomic(const TrackerConfig& c, const Vec2& desired, double heading,
                           const BaseCommand& current) {
  const Vec2 now = worldVelocity(current, heading);
  Vec2 change = desired - now;
  const double maxChange = c.limits.maxAccel * c.cycle;
  if (change.norm() > maxChange) change *= maxChange / change.norm();
  Vec2 next = now + change;
  if (next.norm() > c.limits.maxSpeed) next *= c.limits.maxSpeed / next.norm();
  const Vec2 forward = headingAxis(heading);
  BaseCommand cmd;
  cmd.vx = next.dot(forward);
  cmd.vy = det(forward, next);
  cmd.omega = stepTowards(current.omega, 0.0, c.limits.maxAngularAccel * c.cycle);
  return cmd;
}

BaseCommand trackDifferential(const TrackerConfig& c, const Vec2& desired, double heading,
                              const BaseCommand& current) {
  double speedTarget = 0.0;
  double turnRate = 0.0;
  const double speed = desired.norm();
  if (speed > kNoDirectionSpeed) {
    const AxisAlignment a = alignAxis(desired, heading);
    speedTarget = a.sign * speed;
    turnRate = turnTarget(c, a.axisError);
  }
  BaseCommand cmd;
  cmd.vx = std::clamp(stepTowards(current.vx, speedTarget, c.limits.maxAccel * c.cycle),
                      -c.limits.maxSpeed, c.limits.maxSpeed);
  cmd.omega = std::clamp(stepTowards(current.omega, turnRate, c.limits.maxAngularAccel * c.cycle),
                         -c.limits.maxAngularSpeed, c.limits.maxAngularSpeed);
  return cmd;
}

}  // namespace

std::optional<std::string> checkTrackerConfig(const TrackerConfig& config) {
  if (auto bad = checkBaseLimits(config.limits)) return bad;
  if (!std::isfinite(config.cycle) || config.cycle <= 0.0)
    return std::string("cycle: must be a positive number of seconds");
  if (!(config.trackingError > 0.0 && config.trackingError <= kMaxTrackingError))
    return "tracking_error: " + std::to_string(config.trackingError) +
           " m is not in (0, 0.05] m: the tracking error comes out of the 0.1 m margin, which "
           "must also cover actuation delay, pose noise and state age";
  if (!(config.delay >= 0.0 && config.delay < config.cycle))
    return std::string("delay: must be at least 0 s and shorter than the cycle");
  return std::nullopt;
}

double turnTarget(const TrackerConfig& config, double axisError) {
  const BaseLimits& l = config.limits;
  const double magnitude =
      std::min({std::abs(axisError) / (2.0 * config.cycle),
                std::sqrt(l.maxAngularAccel * std::abs(axisError)), l.maxAngularSpeed});
  return std::copysign(magnitude, axisError);
}

AxisAlignment alignAxis(const Vec2& desired, double heading) {
  const double off = wrapAngle(std::atan2(desired.y(), desired.x()) - heading);
  if (std::abs(off) <= 0.5 * std::numbers::pi) return {off, 1.0};
  return {wrapAngle(off - std::numbers::pi), -1.0};
}

BaseCommand trackVelocity(const TrackerConfig& config, const Vec2& desired, double heading,
                          const BaseCommand& current) {
  const BaseCommand now = clampToSpeeds(config.kind, config.limits, current);
  // A desired velocity that is not a number brakes within the limits.
  const Vec2 want = desired.allFinite() ? desired : Vec2::Zero();
  const BaseCommand cmd = config.kind == BaseKind::kHolonomic
                              ? trackHolonomic(config, want, heading, now)
                              : trackDifferential(config, want, heading, now);
  return clampToSpeeds(config.kind, config.limits, cmd);
}

}  // namespace corca
