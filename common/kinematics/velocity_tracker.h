// Turning the world-frame velocity ORCA chose into the command a base can follow (issue 21,
// item 3), after ORCA for non-holonomic robots (Alonso-Mora, Breitenmoser, Rufli, Beardsley and
// Siegwart 2010): the base tracks the holonomic velocity u with a bounded error eps, and ORCA
// runs with the radius enlarged by eps and picks u only among the velocities the base tracks
// within eps (trackable_velocities.h). docs/realtime.md, "Bases", has the derivation.
//
// The law, recomputed every cycle from the base's pose and its velocity at the cycle's start:
// - holonomic: the base's world velocity moves towards u by at most maxAccel x cycle and stays
//   within maxSpeed; the heading is held (omega brakes to 0).
// - differential drive: the axis of the base (forward or backward, whichever is nearer to u)
//   turns towards u's direction at turnTarget(); the signed speed along the heading moves
//   towards u's signed speed along that axis. Both change by at most their acceleration times
//   the cycle and stay within their maxima, so a base that ramps at its limits reaches every
//   command within the cycle it was given for.
#pragma once

#include <optional>
#include <string>

#include "common/geometry/vec2.h"
#include "common/kinematics/base_model.h"

namespace corca {

// The largest tracking error a differential base may be given: the half of the 0.1 m margin
// that the rest of the budget (actuation delay, pose noise, state age) leaves
// (docs/realtime.md, "Why the margin covers delay, noise and tracking error").
inline constexpr double kMaxTrackingError = 0.05;

// Below this speed (m/s) a desired velocity has no direction worth turning to: a differential
// base brakes without turning.
inline constexpr double kNoDirectionSpeed = 1e-9;

struct TrackerConfig {
  BaseKind kind = BaseKind::kHolonomic;
  BaseLimits limits;
  double cycle = 0.1;           // s between two commands (the agent loop's dt)
  double trackingError = 0.05;  // eps, m: the bound a differential base is held to
  // s from a command to the base acting on it that the bound allows for; 0 leaves the delay to
  // the margin's budget instead.
  double delay = 0.0;
};

// The first unusable value as "field: reason" (limits, a positive cycle, 0 < eps <=
// kMaxTrackingError, 0 <= delay < cycle), or nullopt.
std::optional<std::string> checkTrackerConfig(const TrackerConfig& config);

// The command for the cycle that starts now: `desired` is ORCA's velocity in the world frame,
// `heading` the base's heading, `current` its velocity now in the base frame (the previous
// command, which the base has reached). Always within the limits, speeds and accelerations; a
// desired velocity that is not finite counts as a stop.
BaseCommand trackVelocity(const TrackerConfig& config, const Vec2& desired, double heading,
                          const BaseCommand& current);

// The turn rate a differential base aims for when its axis is `axisError` rad (in [-pi/2,
// pi/2]) off the desired direction: proportional to the error with a time constant of two
// cycles, at most what lets it brake to a stop on the direction at half its angular
// acceleration, at most the maximum turn rate.
double turnTarget(const TrackerConfig& config, double axisError);

// For a differential base: the desired direction `desired` (world) relative to `heading`,
// folded onto the nearer end of the base's axis. `axisError` is the turn left to make, in
// [-pi/2, pi/2]; `sign` is +1 when u lies ahead, -1 when behind (the base reverses).
struct AxisAlignment {
  double axisError = 0.0;
  double sign = 1.0;
};
AxisAlignment alignAxis(const Vec2& desired, double heading);

}  // namespace corca
