// The pose rules of common/robot/pose_filter.h (docs/robot-interface.md "Pose rules"), each on
// values: non-finite poses, late duplicates, jumps, re-anchoring after 10 consistent poses, and
// blindness.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "common/robot/pose_filter.h"
#include "common/robot/pose_log.h"

namespace {

using corca::robot::PoseFilter;
using corca::robot::PoseFilterParams;
using corca::robot::PoseVerdict;
using corca::robot::StampedPose;

StampedPose at(double x, double y, double t) {
  return {{x, y, 0.0}, t, t};
}

PoseFilterParams params() {
  PoseFilterParams p;
  p.max_speed = 1.0;
  p.slack = 0.05;
  p.blind_after = 0.5;
  p.reanchor_count = 10;
  return p;
}

TEST(RosPoseFilter, AcceptsTheFirstPoseAndMotionWithinSpeed) {
  PoseFilter filter(params());
  EXPECT_FALSE(filter.pose());
  EXPECT_EQ(filter.offer(at(1.0, 1.0, 10.0)).verdict, PoseVerdict::kAccepted);
  // 0.1 s at 1 m/s plus 0.05 m slack allows 0.15 m.
  EXPECT_EQ(filter.offer(at(1.14, 1.0, 10.1)).verdict, PoseVerdict::kAccepted);
  EXPECT_DOUBLE_EQ(filter.pose()->pose.x, 1.14);
  EXPECT_EQ(filter.count(PoseVerdict::kAccepted), 2);
}

TEST(RosPoseFilter, IgnoresAndCountsNonFinitePoses) {
  PoseFilter filter(params());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  auto first = filter.offer(at(nan, 0.0, 1.0));
  EXPECT_EQ(first.verdict, PoseVerdict::kNotFinite);
  EXPECT_TRUE(first.first);
  EXPECT_EQ(first.count, 1);
  EXPECT_FALSE(filter.pose());  // a NaN never becomes the anchor
  StampedPose badYaw = at(0.0, 0.0, 1.0);
  badYaw.pose.yaw = inf;
  auto second = filter.offer(badYaw);
  EXPECT_EQ(second.verdict, PoseVerdict::kNotFinite);
  EXPECT_FALSE(second.first);
  EXPECT_EQ(second.count, 2);
  EXPECT_EQ(filter.offer(at(0.0, 0.0, nan)).verdict, PoseVerdict::kNotFinite);
  EXPECT_EQ(filter.count(PoseVerdict::kNotFinite), 3);
}

TEST(RosPoseFilter, IgnoresPosesNoNewerThanTheLastAccepted) {
  PoseFilter filter(params());
  filter.offer(at(0.0, 0.0, 5.0));
  auto same = filter.offer(at(0.0, 0.0, 5.0));
  EXPECT_EQ(same.verdict, PoseVerdict::kNotNewer);
  EXPECT_TRUE(same.first);
  EXPECT_EQ(filter.offer(at(0.0, 0.0, 4.9)).verdict, PoseVerdict::kNotNewer);
  EXPECT_EQ(filter.count(PoseVerdict::kNotNewer), 2);
  EXPECT_DOUBLE_EQ(filter.pose()->stamp, 5.0);
}

TEST(RosPoseFilter, IgnoresAJumpBeyondSpeedTimesAgePlusSlack) {
  PoseFilter filter(params());
  filter.offer(at(0.0, 0.0, 0.0));
  // Allowed after 0.1 s: 0.15 m. 0.16 m is a jump, in any direction.
  auto jump = filter.offer(at(0.0, -0.16, 0.1));
  EXPECT_EQ(jump.verdict, PoseVerdict::kJump);
  EXPECT_TRUE(jump.first);
  EXPECT_EQ(filter.pose()->pose.y, 0.0);
  // A pose consistent with the anchor is still accepted, and forgets the jump.
  EXPECT_EQ(filter.offer(at(0.0, 0.1, 0.2)).verdict, PoseVerdict::kAccepted);
  EXPECT_EQ(filter.pendingReanchor(), 0);
  // The allowance grows with the age: 1 m after 1 s is fine.
  EXPECT_EQ(filter.offer(at(1.0, 0.1, 1.2)).verdict, PoseVerdict::kAccepted);
  auto again = filter.offer(at(5.0, 0.1, 1.3));
  EXPECT_EQ(again.verdict, PoseVerdict::kJump);
  EXPECT_FALSE(again.first);
  EXPECT_EQ(again.count, 2);
}

TEST(RosPoseFilter, TenConsistentPosesAfterAJumpReanchor) {
  PoseFilter filter(params());
  filter.offer(at(0.0, 0.0, 0.0));
  // The odometry resets to 20 m away and moves on from there at 0.5 m/s.
  for (int i = 0; i < 9; ++i) {
    const double t = 0.1 * (i + 1);
    EXPECT_EQ(filter.offer(at(20.0 + 0.05 * i, 0.0, t)).verdict, PoseVerdict::kJump) << i;
    EXPECT_EQ(filter.pendingReanchor(), i + 1);
  }
  EXPECT_DOUBLE_EQ(filter.pose()->pose.x, 0.0);
  auto tenth = filter.offer(at(20.45, 0.0, 1.0));
  EXPECT_EQ(tenth.verdict, PoseVerdict::kReanchored);
  EXPECT_TRUE(tenth.first);
  EXPECT_DOUBLE_EQ(filter.pose()->pose.x, 20.45);
  EXPECT_EQ(filter.pendingReanchor(), 0);
  EXPECT_EQ(filter.offer(at(20.5, 0.0, 1.1)).verdict, PoseVerdict::kAccepted);
}

TEST(RosPoseFilter, InconsistentPosesAfterAJumpDoNotReanchor) {
  PoseFilter filter(params());
  filter.offer(at(0.0, 0.0, 0.0));
  // Jumps that disagree with each other (alternating 20 m and 40 m) restart the run each time.
  for (int i = 0; i < 30; ++i) {
    const double x = i % 2 == 0 ? 20.0 : 40.0;
    EXPECT_EQ(filter.offer(at(x, 0.0, 0.1 * (i + 1))).verdict, PoseVerdict::kJump) << i;
    EXPECT_EQ(filter.pendingReanchor(), 1);
  }
  EXPECT_EQ(filter.count(PoseVerdict::kJump), 30);
  EXPECT_EQ(filter.count(PoseVerdict::kReanchored), 0);
  EXPECT_DOUBLE_EQ(filter.pose()->pose.x, 0.0);
}

TEST(RosPoseFilter, ReanchorCountIsAParameter) {
  PoseFilterParams p = params();
  p.reanchor_count = 3;
  PoseFilter filter(p);
  filter.offer(at(0.0, 0.0, 0.0));
  EXPECT_EQ(filter.offer(at(9.0, 0.0, 0.1)).verdict, PoseVerdict::kJump);
  EXPECT_EQ(filter.offer(at(9.0, 0.0, 0.2)).verdict, PoseVerdict::kJump);
  EXPECT_EQ(filter.offer(at(9.0, 0.0, 0.3)).verdict, PoseVerdict::kReanchored);
}

TEST(RosPoseFilter, BlindWithoutAnAcceptedPoseForTheBound) {
  PoseFilter filter(params());
  EXPECT_TRUE(filter.blind(0.0));  // no pose yet
  StampedPose p = at(0.0, 0.0, 100.0);
  p.received = 3.0;  // the agent's clock differs from the robot's
  filter.offer(p);
  EXPECT_FALSE(filter.blind(3.0));
  EXPECT_FALSE(filter.blind(3.5));
  EXPECT_TRUE(filter.blind(3.51));
  // Ignored poses do not cure blindness.
  StampedPose jump = at(50.0, 0.0, 101.0);
  jump.received = 3.6;
  filter.offer(jump);
  EXPECT_TRUE(filter.blind(3.6));
  StampedPose next = at(0.5, 0.0, 101.0);
  next.received = 3.7;
  EXPECT_EQ(filter.offer(next).verdict, PoseVerdict::kAccepted);
  EXPECT_FALSE(filter.blind(3.7));
  EXPECT_TRUE(filter.blind(std::numeric_limits<double>::quiet_NaN()));
}

}  // namespace

namespace {

using corca::robot::BlindWatch;
using corca::robot::poseSummary;
using corca::robot::poseWarning;

TEST(RosPoseLog, FirstIgnoredPoseOfEachKindIsALineNamingTheRobotThenCounts) {
  PoseFilter filter(params());
  filter.offer(at(0.0, 0.0, 0.0));
  const auto first = poseWarning("robot7", filter.offer(at(9.0, 0.0, 0.1)));
  ASSERT_TRUE(first);
  EXPECT_EQ(*first, "robot robot7: pose ignored (jump); further ones are counted");
  EXPECT_FALSE(poseWarning("robot7", filter.offer(at(19.0, 0.0, 0.2))));
  const auto nan = poseWarning("robot7", filter.offer(at(std::nan(""), 0.0, 0.3)));
  ASSERT_TRUE(nan);
  EXPECT_NE(nan->find("not finite"), std::string::npos);
  EXPECT_FALSE(poseWarning("robot7", filter.offer(at(0.05, 0.0, 0.3))));  // accepted
  EXPECT_EQ(poseSummary("robot7", filter),
            "robot robot7: 2 poses accepted, 3 ignored (1 not finite, 0 not newer, 2 jumps), 0 "
            "re-anchored");
}

TEST(RosPoseLog, ReanchoringIsAlwaysLogged) {
  PoseFilterParams p = params();
  p.reanchor_count = 2;
  PoseFilter filter(p);
  filter.offer(at(0.0, 0.0, 0.0));
  filter.offer(at(9.0, 0.0, 0.1));
  const auto line = poseWarning("r1", filter.offer(at(9.0, 0.0, 0.2)));
  ASSERT_TRUE(line);
  EXPECT_NE(line->find("re-anchored"), std::string::npos);
}

TEST(RosPoseLog, BlindChangesAreLoggedOnce) {
  BlindWatch watch;
  EXPECT_FALSE(watch.update("r1", false, 0.5));
  const auto blind = watch.update("r1", true, 0.5);
  ASSERT_TRUE(blind);
  EXPECT_NE(blind->find("robot r1: blind"), std::string::npos);
  EXPECT_NE(blind->find("commanding zero"), std::string::npos);
  EXPECT_FALSE(watch.update("r1", true, 0.5));
  const auto sees = watch.update("r1", false, 0.5);
  ASSERT_TRUE(sees);
  EXPECT_EQ(*sees, "robot r1: sees again");
}

}  // namespace
