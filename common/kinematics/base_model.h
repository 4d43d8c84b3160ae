// The robot bases corca can drive (issue 21, item 3): what kind of base a robot has, its speed
// and acceleration limits, its pose and the command it takes.
//
// Frames: a pose is in corca's world frame (docs/architecture.md's grid convention: x right, y
// down, metres). The heading is the angle of the robot's forward axis, atan2(forward.y,
// forward.x), so +omega turns the forward axis from +x towards +y. A command is in the robot's
// base frame as ROS's geometry_msgs/Twist has it: vx along the forward axis, vy along the axis
// the heading reaches a quarter turn later (ROS's "left" in a right-handed map frame), omega the
// heading's rate. Mapping corca's y-down frame onto a ROS map frame flips y and the sign of the
// heading and omega; that belongs to the robot interface, not here.
#pragma once

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <string_view>

#include "common/geometry/vec2.h"

namespace corca {

enum class BaseKind {
  kHolonomic,     // moves in any direction: vx, vy and omega are free
  kDifferential,  // differential drive: vy is always 0
};

// "holonomic" or "diff-drive".
const char* baseKindName(BaseKind kind);
// The kind a name denotes, or nullopt for anything else.
std::optional<BaseKind> parseBaseKind(std::string_view name);
// "holonomic, diff-drive".
std::string baseKindNames();
// The one error for a name parseBaseKind() refuses, for the caller to prefix with where it came
// from (flag, file and line, agent): `unknown base kind "x" (expected holonomic, diff-drive)`.
std::string unknownBaseKind(std::string_view name);

// Limits of a base, the targets as defaults. maxAccel bounds the change of the linear
// velocity vector for a holonomic base and of vx for a differential one.
struct BaseLimits {
  double maxSpeed = 1.0;         // m/s
  double maxAngularSpeed = 2.0;  // rad/s
  double maxAccel = 2.0;         // m/s^2
  double maxAngularAccel = 6.0;  // rad/s^2
};

// The first limit that is not a positive finite number, as "name: reason", or nullopt.
std::optional<std::string> checkBaseLimits(const BaseLimits& limits);

struct Pose2 {
  Vec2 position = Vec2::Zero();
  double heading = 0.0;  // rad
};

// A velocity command in the base frame (see the header comment).
struct BaseCommand {
  double vx = 0.0;     // m/s forward
  double vy = 0.0;     // m/s sideways; 0 for a differential base
  double omega = 0.0;  // rad/s
};

// The unit forward axis of a heading, and a base-frame velocity turned into the world frame.
inline Vec2 headingAxis(double heading) {
  return Vec2(std::cos(heading), std::sin(heading));
}
inline Vec2 worldVelocity(const BaseCommand& c, double heading) {
  const double ch = std::cos(heading);
  const double sh = std::sin(heading);
  return Vec2(ch * c.vx - sh * c.vy, sh * c.vx + ch * c.vy);
}

// `from` moved towards `to` by at most `maxStep`: a rate limit applied over one step.
inline double stepTowards(double from, double to, double maxStep) {
  return from + std::clamp(to - from, -maxStep, maxStep);
}

// The angle a wrapped into (-pi, pi].
double wrapAngle(double a);

// `c` within the limits' speeds for a base of `kind`: vy zeroed for a differential base, the
// linear speed (the norm of (vx, vy) for a holonomic base, |vx| for a differential one) and
// |omega| cut to their maxima; a command with a component that is not finite becomes a stop.
// Accelerations are the integrator's business (base_body.h).
BaseCommand clampToSpeeds(BaseKind kind, const BaseLimits& limits, BaseCommand c);

}  // namespace corca
