#include "common/kinematics/base_model.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace corca {

const char* baseKindName(BaseKind kind) {
  switch (kind) {
    case BaseKind::kHolonomic:
      return "holonomic";
    case BaseKind::kDifferential:
      return "diff-drive";
  }
  return "unknown";
}

std::optional<BaseKind> parseBaseKind(std::string_view name) {
  for (const BaseKind kind : {BaseKind::kHolonomic, BaseKind::kDifferential})
    if (name == baseKindName(kind)) return kind;
  return std::nullopt;
}

std::string baseKindNames() {
  std::string names = baseKindName(BaseKind::kHolonomic);
  names.append(", ").append(baseKindName(BaseKind::kDifferential));
  return names;
}

std::string unknownBaseKind(std::string_view name) {
  return "unknown base kind \"" + std::string(name) + "\" (expected " + baseKindNames() + ")";
}

std::optional<std::string> checkBaseLimits(const BaseLimits& limits) {
  const std::pair<const char*, double> fields[] = {
      {"max_speed", limits.maxSpeed},
      {"max_angular_speed", limits.maxAngularSpeed},
      {"max_accel", limits.maxAccel},
      {"max_angular_accel", limits.maxAngularAccel},
  };
  for (const auto& [name, value] : fields)
    if (!std::isfinite(value) || value <= 0.0)
      return std::string(name) + ": must be a positive number";
  return std::nullopt;
}

double wrapAngle(double a) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  a = std::fmod(a, kTwoPi);
  if (a <= -std::numbers::pi) a += kTwoPi;
  if (a > std::numbers::pi) a -= kTwoPi;
  return a;
}

BaseCommand clampToSpeeds(BaseKind kind, const BaseLimits& limits, BaseCommand c) {
  // A command that is not a number stops the base rather than reaching the motors.
  if (!std::isfinite(c.vx) || !std::isfinite(c.vy) || !std::isfinite(c.omega)) return {};
  if (kind == BaseKind::kDifferential) c.vy = 0.0;
  const double speed = std::hypot(c.vx, c.vy);
  if (speed > limits.maxSpeed) {
    const double s = limits.maxSpeed / speed;
    c.vx *= s;
    c.vy *= s;
  }
  c.omega = std::clamp(c.omega, -limits.maxAngularSpeed, limits.maxAngularSpeed);
  return c;
}

}  // namespace corca
