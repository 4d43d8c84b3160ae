// The real-time world's base integrator and pose noise (issue 21, item 4): delay, acceleration
// limits, exact motion at constant velocity, bad commands, and noise that never accumulates.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "common/kinematics/base_body.h"
#include "common/kinematics/pose_noise.h"

namespace corca {
namespace {

constexpr double kBodyStep = 0.005;  // the world's 200 Hz

TEST(KinematicsBody, CommandActsAfterTheDelayAndRampsAtTheAccelerationLimit) {
  BaseBody body(BaseKind::kDifferential, BaseLimits{}, 0.02, Pose2{});
  body.command(0.0, BaseCommand{1.0, 0.0, 0.0});
  body.advanceTo(0.02, kBodyStep);
  EXPECT_EQ(body.velocity().vx, 0.0);  // still before the delay
  EXPECT_EQ(body.pose().position, Vec2::Zero());
  body.advanceTo(0.27, kBodyStep);
  EXPECT_NEAR(body.velocity().vx, 0.5, 1e-12);  // 0.25 s at 2 m/s^2
  body.advanceTo(1.0, kBodyStep);
  EXPECT_NEAR(body.velocity().vx, 1.0, 1e-12);
  // Ramp 0.5 s (0.25 m) from 0.02 s, then 1 m/s: at 1 s, 0.25 + 0.48.
  EXPECT_NEAR(body.pose().position.x(), 0.73, 1e-9);
  EXPECT_NEAR(body.pose().position.y(), 0.0, 1e-12);
}

TEST(KinematicsBody, ConstantTurnClosesItsCircle) {
  const BaseCommand turning{1.0, 0.0, 1.0};
  BaseBody body(BaseKind::kDifferential, BaseLimits{}, 0.0, Pose2{}, 0.0, turning);
  body.advanceTo(std::numbers::pi, kBodyStep);
  // Half a circle of radius 1 from the origin heading +x: at (0, 2), heading pi.
  EXPECT_NEAR(body.pose().position.x(), 0.0, 1e-6);
  EXPECT_NEAR(body.pose().position.y(), 2.0, 1e-6);
  EXPECT_NEAR(std::abs(body.pose().heading), std::numbers::pi, 1e-9);
  body.advanceTo(2.0 * std::numbers::pi, kBodyStep);
  EXPECT_NEAR(body.pose().position.norm(), 0.0, 1e-6);
}

TEST(KinematicsBody, SpeedsAreCutAndCountedSidewaysIsDroppedForDifferential) {
  BaseBody diff(BaseKind::kDifferential, BaseLimits{}, 0.0, Pose2{});
  diff.command(0.0, BaseCommand{0.5, 0.3, 0.0});
  diff.command(0.0, BaseCommand{0.5, 0.0, 9.0});
  diff.advanceTo(2.0, kBodyStep);
  EXPECT_EQ(diff.clampedCommands(), 2);
  EXPECT_DOUBLE_EQ(diff.velocity().vy, 0.0);
  EXPECT_DOUBLE_EQ(diff.velocity().omega, 2.0);

  BaseBody holo(BaseKind::kHolonomic, BaseLimits{}, 0.0, Pose2{Vec2::Zero(), 0.0}, 0.0,
                BaseCommand{0.0, 0.6, 0.0});
  holo.advanceTo(1.0, kBodyStep);
  EXPECT_NEAR(holo.pose().position.y(), 0.6, 1e-12);
  EXPECT_EQ(holo.clampedCommands(), 0);
}

TEST(KinematicsBody, CommandsAndTimeGoOnlyForward) {
  BaseBody body(BaseKind::kHolonomic, BaseLimits{}, 0.02, Pose2{}, 5.0);
  body.command(5.1, BaseCommand{});
  EXPECT_THROW(body.command(5.0, BaseCommand{}), std::invalid_argument);
  body.advanceTo(6.0, kBodyStep);
  EXPECT_THROW(body.advanceTo(5.5, kBodyStep), std::invalid_argument);
  EXPECT_THROW(body.advanceTo(7.0, 0.0), std::invalid_argument);
  EXPECT_THROW(BaseBody(BaseKind::kHolonomic, BaseLimits{}, -0.01, Pose2{}), std::invalid_argument);
}

TEST(KinematicsNoise, SameKeySameNoiseAndItNeverAccumulates) {
  const PoseNoise noise;  // 0.01 m, 0.01 rad
  const Pose2 truth{Vec2(3.0, 4.0), 0.5};
  const Pose2 a = publishedPose(noise, 7, 42, truth);
  const Pose2 b = publishedPose(noise, 7, 42, truth);
  EXPECT_EQ(a.position, b.position);
  EXPECT_EQ(a.heading, b.heading);
  EXPECT_NE(publishedPose(noise, 8, 42, truth).position, a.position);
  EXPECT_NE(publishedPose(noise, 7, 43, truth).position, a.position);
  PoseNoise other = noise;
  other.seed = 2;
  EXPECT_NE(publishedPose(other, 7, 42, truth).position, a.position);

  // Over many samples of one true pose the error keeps its sigma: it is drawn afresh each time.
  constexpr int kSamples = 20000;
  double sum = 0.0;
  double sumSq = 0.0;
  double headingSq = 0.0;
  double last = 0.0;
  for (int i = 0; i < kSamples; ++i) {
    const Pose2 p = publishedPose(noise, 3, static_cast<std::uint64_t>(i), truth);
    const double dx = p.position.x() - truth.position.x();
    sum += dx;
    sumSq += dx * dx;
    headingSq += (p.heading - truth.heading) * (p.heading - truth.heading);
    if (i == kSamples - 1) last = (p.position - truth.position).norm();
  }
  EXPECT_NEAR(sum / kSamples, 0.0, 3e-4);
  EXPECT_NEAR(std::sqrt(sumSq / kSamples), 0.01, 5e-4);
  EXPECT_NEAR(std::sqrt(headingSq / kSamples), 0.01, 5e-4);
  EXPECT_LT(last, 0.06);

  PoseNoise none;
  none.positionSigma = 0.0;
  none.headingSigma = 0.0;
  EXPECT_EQ(publishedPose(none, 1, 1, truth).position, truth.position);
  none.headingSigma = -1.0;
  EXPECT_EQ(checkPoseNoise(none).value_or(""), "pose_noise_heading: must be at least 0 rad");
}

}  // namespace
}  // namespace corca
