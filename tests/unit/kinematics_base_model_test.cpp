// The base model (issue 21, item 3): base kinds by name, limits, frames and speed clamping.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "common/kinematics/base_model.h"

namespace corca {
namespace {

TEST(KinematicsBaseModel, BaseKindNamesRoundTripAndNothingElseParses) {
  for (const BaseKind kind : {BaseKind::kHolonomic, BaseKind::kDifferential})
    EXPECT_EQ(parseBaseKind(baseKindName(kind)), kind);
  EXPECT_EQ(parseBaseKind("diff-drive"), BaseKind::kDifferential);
  for (const char* bad : {"", "diff_drive", "Holonomic", "differential", "holonomic "})
    EXPECT_FALSE(parseBaseKind(bad).has_value()) << bad;
  EXPECT_EQ(baseKindNames(), "holonomic, diff-drive");
  EXPECT_EQ(unknownBaseKind("diff_drive"),
            "unknown base kind \"diff_drive\" (expected holonomic, diff-drive)");
}

TEST(KinematicsBaseModel, LimitsMustBePositiveNumbersNamingTheField) {
  EXPECT_FALSE(checkBaseLimits(BaseLimits{}).has_value());
  BaseLimits l;
  l.maxAngularAccel = 0.0;
  EXPECT_EQ(checkBaseLimits(l).value_or(""), "max_angular_accel: must be a positive number");
  l = BaseLimits{};
  l.maxSpeed = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(checkBaseLimits(l).value_or(""), "max_speed: must be a positive number");
}

TEST(KinematicsBaseModel, BaseFrameTurnsWithTheHeading) {
  // Heading a quarter turn: forward is world +y, the base's +y axis is world -x.
  const Vec2 w = worldVelocity(BaseCommand{1.0, 0.5, 0.0}, 0.5 * std::numbers::pi);
  EXPECT_NEAR(w.x(), -0.5, 1e-12);
  EXPECT_NEAR(w.y(), 1.0, 1e-12);
  EXPECT_NEAR(wrapAngle(3.0 * std::numbers::pi), std::numbers::pi, 1e-12);
  EXPECT_NEAR(wrapAngle(-std::numbers::pi), std::numbers::pi, 1e-12);
  EXPECT_NEAR(wrapAngle(-0.5), -0.5, 1e-15);
}

TEST(KinematicsBaseModel, ClampKeepsSpeedsAndDropsSidewaysForDifferential) {
  const BaseLimits l;
  const BaseCommand diff = clampToSpeeds(BaseKind::kDifferential, l, {-3.0, 0.4, 5.0});
  EXPECT_DOUBLE_EQ(diff.vx, -1.0);
  EXPECT_DOUBLE_EQ(diff.vy, 0.0);
  EXPECT_DOUBLE_EQ(diff.omega, 2.0);
  const BaseCommand holo = clampToSpeeds(BaseKind::kHolonomic, l, {3.0, 4.0, -0.5});
  EXPECT_NEAR(holo.vx, 0.6, 1e-12);
  EXPECT_NEAR(holo.vy, 0.8, 1e-12);
  EXPECT_DOUBLE_EQ(holo.omega, -0.5);
  const BaseCommand nan =
      clampToSpeeds(BaseKind::kHolonomic, l, {0.5, std::numeric_limits<double>::quiet_NaN(), 0.1});
  EXPECT_EQ(nan.vx, 0.0);
  EXPECT_EQ(nan.vy, 0.0);
  EXPECT_EQ(nan.omega, 0.0);
}

}  // namespace
}  // namespace corca
