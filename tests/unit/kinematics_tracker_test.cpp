// Velocity tracking (issue 21, item 3): commands within the limits, and the error bound of
// trackable_velocities.h against the world's own integrator (base_body.h) over many random
// headings, states and desired velocities.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "common/kinematics/base_body.h"
#include "common/kinematics/trackable_velocities.h"
#include "common/kinematics/velocity_tracker.h"
#include "common/random/splitmix64.h"

namespace corca {
namespace {

constexpr double kTrackerStep = 0.005;  // the world's integration step
constexpr int kTrackerCycles = 50;      // 5 s: every turn has settled by then

TrackerConfig diffDriveTracker(double delay = 0.0) {
  TrackerConfig c;
  c.kind = BaseKind::kDifferential;
  c.delay = delay;
  return c;
}

// Holds `desired` from now on and lets the body follow trackVelocity() every cycle: the largest
// distance between the body and the holonomic path p(0) + desired t, looked at every step.
double trackingError(const TrackerConfig& c, const Vec2& desired, double heading,
                     const BaseCommand& current) {
  BaseBody body(c.kind, c.limits, c.delay, Pose2{Vec2(5.0, 5.0), heading}, 0.0, current);
  const Vec2 start = body.pose().position;
  BaseCommand previous = current;
  double worst = 0.0;
  const int steps = static_cast<int>(std::lround(c.cycle / kTrackerStep));
  for (int k = 0; k < kTrackerCycles; ++k) {
    const double t = k * c.cycle;
    previous = trackVelocity(c, desired, body.pose().heading, previous);
    body.command(t, previous);
    for (int j = 1; j <= steps; ++j) {
      body.advanceTo(t + j * kTrackerStep, kTrackerStep);
      worst = std::max(worst, (body.pose().position - start - desired * body.time()).norm());
    }
  }
  return worst;
}

double drawBetween(SplitMix64& rng, double lo, double hi) {
  return lo + (hi - lo) * rng.unit();
}

// A random point of a convex polygon, leaning towards its corners (where the bound is tight).
Vec2 drawInPolygon(const std::vector<Vec2>& polygon, SplitMix64& rng) {
  Vec2 sum = Vec2::Zero();
  double weights = 0.0;
  for (const Vec2& p : polygon) {
    const double w = std::pow(rng.unit(), 4.0);
    sum += w * p;
    weights += w;
  }
  return weights > 0.0 ? Vec2(sum / weights) : polygon.front();
}

bool insideAllHalfPlanes(const std::vector<HalfPlane>& lines, const Vec2& v) {
  for (const HalfPlane& l : lines)
    if (det(l.direction, v - l.point) < -1e-9) return false;
  return true;
}

TEST(KinematicsTracker, ConfigRefusesATrackingErrorAboveHalfTheMargin) {
  EXPECT_FALSE(checkTrackerConfig(diffDriveTracker()).has_value());
  TrackerConfig c = diffDriveTracker();
  c.trackingError = 0.06;
  const std::string why = checkTrackerConfig(c).value_or("");
  EXPECT_EQ(why.rfind("tracking_error: 0.06", 0), 0u) << why;
  c.trackingError = 0.05;
  c.delay = 0.1;
  EXPECT_EQ(checkTrackerConfig(c).value_or("").rfind("delay:", 0), 0u);
}

TEST(KinematicsTracker, CommandsStayWithinSpeedsAndAccelerations) {
  SplitMix64 rng(11);
  for (const BaseKind kind : {BaseKind::kHolonomic, BaseKind::kDifferential}) {
    TrackerConfig c;
    c.kind = kind;
    const BaseLimits& l = c.limits;
    for (int i = 0; i < 2000; ++i) {
      const double heading = drawBetween(rng, -4.0, 4.0);
      const BaseCommand current = clampToSpeeds(
          kind, l, {drawBetween(rng, -1, 1), drawBetween(rng, -1, 1), drawBetween(rng, -2, 2)});
      const Vec2 desired(drawBetween(rng, -3, 3), drawBetween(rng, -3, 3));
      const BaseCommand cmd = trackVelocity(c, desired, heading, current);
      ASSERT_LE(std::hypot(cmd.vx, cmd.vy), l.maxSpeed + 1e-12);
      ASSERT_LE(std::abs(cmd.omega), l.maxAngularSpeed + 1e-12);
      ASSERT_LE(std::abs(cmd.omega - current.omega), l.maxAngularAccel * c.cycle + 1e-12);
      const Vec2 change = worldVelocity(cmd, heading) - worldVelocity(current, heading);
      ASSERT_LE(change.norm(), l.maxAccel * c.cycle + 1e-12);
      if (kind == BaseKind::kDifferential) {
        ASSERT_EQ(cmd.vy, 0.0);
      }
    }
  }
}

TEST(KinematicsTracker, DifferentialTurnsTowardsTheVelocityAndReversesForOneBehind) {
  const TrackerConfig c = diffDriveTracker();
  // Facing +x at rest; desired along +y (a quarter turn counter-clockwise, a hair ahead).
  const BaseCommand left = trackVelocity(c, Vec2(0.01, 0.5), 0.0, {});
  EXPECT_GT(left.omega, 0.0);
  EXPECT_GT(left.vx, 0.0);
  // Desired behind and a little to the right (-y): back up, turning the rear towards it.
  const BaseCommand back = trackVelocity(c, Vec2(-0.5, -0.1), 0.0, {});
  EXPECT_LT(back.vx, 0.0);
  EXPECT_GT(back.omega, 0.0);
  EXPECT_EQ(trackVelocity(c, Vec2::Zero(), 0.0, {}).omega, 0.0);
}

TEST(KinematicsTracker, BoundCoversTheIntegratedErrorOfAnyVelocity) {
  // The bound is an upper bound for every desired velocity, trackable or not.
  for (const double delay : {0.0, 0.02}) {
    const TrackerConfig c = diffDriveTracker(delay);
    SplitMix64 rng(5);
    int bounded = 0;
    for (int i = 0; i < 150; ++i) {
      const double heading = drawBetween(rng, -3.2, 3.2);
      const BaseCommand current{drawBetween(rng, -1, 1), 0.0, drawBetween(rng, -2, 2)};
      const double speed = drawBetween(rng, 0.0, 1.0);
      const double angle = drawBetween(rng, -3.2, 3.2);
      const Vec2 desired = speed * Vec2(std::cos(angle), std::sin(angle));
      const double bound = trackingErrorBound(c, desired, heading, current);
      if (!std::isfinite(bound)) continue;
      ++bounded;
      EXPECT_LE(trackingError(c, desired, heading, current), bound + 1e-4)
          << "heading " << heading << " v0 " << current.vx << " w0 " << current.omega << " desired "
          << desired.transpose() << " delay " << delay;
    }
    EXPECT_GT(bounded, 100);
  }
}

TEST(KinematicsTracker, EveryVelocityOfTheSetIsTrackedWithinEps) {
  for (const double delay : {0.0, 0.02}) {
    const TrackerConfig c = diffDriveTracker(delay);
    SplitMix64 rng(3);
    int tried = 0;
    double worst = 0.0;
    for (int i = 0; i < 150; ++i) {
      const double heading = drawBetween(rng, -3.2, 3.2);
      // Half the cases at rest or straight: the states a run spends most time in.
      BaseCommand current{drawBetween(rng, -1, 1), 0.0, drawBetween(rng, -2, 2)};
      if (i % 2 == 0) current.omega = 0.0;
      const TrackableSet set = trackableSet(c, heading, current);
      if (set.polygon.empty()) continue;
      ++tried;
      // A corner (where the bound is tightest) or a point inside.
      const Vec2 desired = i % 3 == 0 ? drawInPolygon(set.polygon, rng)
                                      : set.polygon[static_cast<std::size_t>(
                                            rng.below(static_cast<int>(set.polygon.size())))];
      ASSERT_TRUE(insideAllHalfPlanes(set.halfPlanes, desired));
      ASSERT_TRUE(insideAllHalfPlanes(set.halfPlanes, set.best));
      const double error = trackingError(c, desired, heading, current);
      worst = std::max(worst, error);
      EXPECT_LE(error, c.trackingError)
          << "heading " << heading << " v0 " << current.vx << " w0 " << current.omega << " desired "
          << desired.transpose() << " delay " << delay;
    }
    EXPECT_GT(tried, 100);
    // The set is not needlessly small: its corners come within a third of eps.
    EXPECT_GT(worst, c.trackingError / 3.0);
  }
}

TEST(KinematicsTracker, AVelocityOutsideTheSetCanMissByMoreThanEps) {
  // From rest facing +x, half a metre per second sideways is far outside the set.
  const TrackerConfig c = diffDriveTracker();
  const Vec2 sideways(0.0, 0.5);
  const TrackableSet set = trackableSet(c, 0.0, {});
  ASSERT_FALSE(set.polygon.empty());
  EXPECT_FALSE(insideAllHalfPlanes(set.halfPlanes, sideways));
  EXPECT_GT(trackingError(c, sideways, 0.0, {}), c.trackingError);
  // At rest the base can keep still and creep a little in every direction.
  EXPECT_TRUE(insideAllHalfPlanes(set.halfPlanes, Vec2::Zero()));
  EXPECT_TRUE(insideAllHalfPlanes(set.halfPlanes, Vec2(0.0, 0.03)));
  EXPECT_TRUE(insideAllHalfPlanes(set.halfPlanes, Vec2(0.3, 0.0)));
}

TEST(KinematicsTracker, HolonomicSetIsOneCycleOfAccelerationAroundTheVelocity) {
  TrackerConfig c;
  const BaseCommand current{0.5, 0.2, 0.0};
  const double heading = 1.0;
  const TrackableSet set = trackableSet(c, heading, current);
  ASSERT_EQ(set.polygon.size(), 12u);
  const Vec2 now = worldVelocity(current, heading);
  EXPECT_NEAR((set.best - now).norm(), 0.0, 1e-12);
  for (const Vec2& p : set.polygon) EXPECT_NEAR((p - now).norm(), 0.2, 1e-12);
  SplitMix64 rng(9);
  for (int i = 0; i < 40; ++i) {
    const Vec2 desired = drawInPolygon(set.polygon, rng);
    // Within a cycle's acceleration the error is at most maxAccel cycle^2 / 2 = 0.01 m.
    EXPECT_LE(trackingError(c, desired, heading, current), 0.01 + 1e-9);
  }
}

TEST(KinematicsTracker, SetHalfPlanesWorkAsHardLinesOfTheLinearProgram) {
  // From rest facing +y, with the preferred velocity a full speed to the side, the program's
  // answer stays inside the set: slow, and mostly along the heading.
  const TrackerConfig c = diffDriveTracker();
  const double heading = 0.5 * std::numbers::pi;
  const TrackableSet set = trackableSet(c, heading, {});
  ASSERT_FALSE(set.halfPlanes.empty());
  std::vector<HalfPlane> scratch;
  const Vec2 v = solveVelocity(set.halfPlanes, set.halfPlanes.size(), 1.0, Vec2(1.0, 0.0), scratch);
  EXPECT_TRUE(insideAllHalfPlanes(set.halfPlanes, v));
  EXPECT_GT(v.x(), 0.0);
  EXPECT_LE(trackingErrorBound(c, v, heading, {}), c.trackingError + 1e-9);
}

TEST(KinematicsTracker, DifferentialBaseReachesGoalsInEveryDirectionThroughItsSet) {
  // The agent's recipe without neighbours: the set as hard lines, the program's answer tracked.
  // From rest facing +x, goals 5 m away ahead, aside and behind are reached (within the goal
  // tolerance) in under 8 s; slowing onto the goal alone takes a holonomic agent about 6.3 s.
  const TrackerConfig c = diffDriveTracker(0.02);
  for (const double goalAngle : {0.0, 1.0, 2.0, 3.1, -1.6}) {
    const Vec2 goal = 5.0 * Vec2(std::cos(goalAngle), std::sin(goalAngle));
    BaseBody body(c.kind, c.limits, c.delay, Pose2{});
    BaseCommand previous;
    std::vector<HalfPlane> scratch;
    int cycle = 0;
    for (; cycle < 80 && (goal - body.pose().position).norm() >= 0.1; ++cycle) {
      const Vec2 toGoal = goal - body.pose().position;
      const Vec2 preferred = toGoal.normalized() * std::min(1.0, toGoal.norm());
      const TrackableSet set = trackableSet(c, body.pose().heading, previous);
      ASSERT_FALSE(set.halfPlanes.empty()) << "goal angle " << goalAngle << " cycle " << cycle;
      const Vec2 u = solveVelocity(set.halfPlanes, set.halfPlanes.size(), 1.0, preferred, scratch);
      previous = trackVelocity(c, u, body.pose().heading, previous);
      body.command(cycle * c.cycle, previous);
      body.advanceTo((cycle + 1) * c.cycle, kTrackerStep);
    }
    EXPECT_LT(cycle, 80) << "goal angle " << goalAngle;
  }
}

}  // namespace
}  // namespace corca
