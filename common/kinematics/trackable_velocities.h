// The holonomic velocities a base tracks within its error bound eps (issue 21, item 3): Alonso-
// Mora et al. 2010's set of allowed holonomic velocities, for the law of velocity_tracker.h and
// the base's speed and acceleration limits, as a convex polygon ORCA's linear program takes as
// extra hard half-planes.
//
// The bound. Hold u from now on and let the base follow trackVelocity() every cycle. Its
// position error against the holonomic path, p(t) - p(0) - u t, is the integral of v h - u,
// where v is its signed speed along its heading h. With a the end of its axis it turns to and s
// u's signed speed along a (u = s a):  v h - u = (v - s) h + s (h - a), so for every t
//   |p(t) - p(0) - u t| <= integral |v - s| + |s| integral |h - a|
//                        = (s - v0)^2 / (2 maxAccel) + |s - v0| delay  +  |s| turnCost
// The first term is the speed's ramp at maxAccel from its current v0 (exact: the tracker steps
// the command by maxAccel x cycle, which the base reaches within the cycle). turnCost is the
// integral of |h - a| = 2 sin(|angle left| / 2) over the turn, found by running the tracker's
// angular law against the angular limits, cycle by cycle (the turn does not depend on s).
// For a holonomic base the heading holds and the bound is the ramp term alone.
#pragma once

#include <vector>

#include "common/geometry/vec2.h"
#include "common/kinematics/base_model.h"
#include "common/kinematics/velocity_tracker.h"
#include "common/orca/linear_program.h"

namespace corca {

// The integral of |h - a| over the turn of a differential base whose axis is `axisError` rad
// (in [-pi/2, pi/2]) off a, starting at turn rate `omega`; infinity when the turn would swing
// the axis past a quarter turn (the law would then turn to the axis's other end) or does not
// settle within 10 s.
double turnCost(const TrackerConfig& config, double axisError, double omega);

// Signed speeds s along an axis: [lo, hi], empty when lo > hi.
struct SpeedRange {
  double lo = 0.0;
  double hi = -1.0;
  bool empty() const { return lo > hi; }
};

// The signed speeds along the axis `axisError` rad off the heading (in [-pi/2, pi/2]) that a
// differential base moving at `current` tracks within eps, within maxSpeed. A convex bound in s,
// so the speeds form one interval. For the holonomic case see trackableSet().
SpeedRange trackableSpeeds(const TrackerConfig& config, double axisError,
                           const BaseCommand& current);

// The bound above on the tracking error of `desired` (world frame) for a base at `heading`
// moving at `current` (base frame); infinity above maxSpeed or when the turn does not settle.
double trackingErrorBound(const TrackerConfig& config, const Vec2& desired, double heading,
                          const BaseCommand& current);

struct TrackableSet {
  // World-frame vertices, counter-clockwise, of a convex polygon every point of which the base
  // tracks within eps (the bound above); empty when no polygon with an inside was found (a
  // differential base turning fast at full speed may track almost nothing).
  std::vector<Vec2> polygon;
  // The polygon's edges in the linear program's form (common/orca/linear_program.h: allowed to
  // the left of each direction), to pass to solveVelocity() among its hard lines.
  std::vector<HalfPlane> halfPlanes;
  // The velocity the base tracks best (smallest bound); inside the polygon when there is one.
  Vec2 best = Vec2::Zero();
};

// The trackable set of a base at `heading` moving at `current`. Holonomic: a 12-gon inscribed in
// the disc of velocities within maxAccel x cycle of the current one (each reached within one
// cycle, error at most maxAccel cycle^2 / 2 + maxAccel cycle delay, shrunk should that exceed
// eps). Differential: the convex hull of the ends of the speed ranges along `directions` axes
// spread over the half turn (denser near the heading), whose edges are pulled in towards `best`
// until the bound holds at the corners and midpoint of every edge (a point inside lies on an
// axis between two boundary points of one speed range, so the whole polygon is trackable once
// its boundary is; the boundary is checked at those points, not everywhere).
TrackableSet trackableSet(const TrackerConfig& config, double heading, const BaseCommand& current,
                          int directions = 17);

}  // namespace corca
