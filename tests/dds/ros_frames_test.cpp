// Frames, stamps and names of the robot interface (common/robot): quaternion <-> yaw, the
// odometry-to-map mapping, builtin_interfaces/Time, and ROS 2's rules for namespaces, topics and
// frame ids.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "common/robot/frames.h"
#include "common/robot/ros_names.h"
#include "common/robot/stamp.h"

namespace {

using namespace corca::robot;
constexpr double kPi = std::numbers::pi;

TEST(RosFrames, YawRoundTripsThroughTheQuaternion) {
  for (double yaw : {0.0, 0.3, -1.2, kPi / 2, 3.0, -3.0}) {
    const Quaternion q = quaternionOfYaw(yaw);
    EXPECT_NEAR(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w, 1.0, 1e-15);
    EXPECT_NEAR(yawOfQuaternion(q), yaw, 1e-12) << yaw;
  }
  EXPECT_NEAR(std::abs(yawOfQuaternion(quaternionOfYaw(kPi))), kPi, 1e-12);
  // A scaled quaternion has the same heading; the zero quaternion has none.
  Quaternion q = quaternionOfYaw(0.7);
  q.z *= 3.0;
  q.w *= 3.0;
  EXPECT_NEAR(yawOfQuaternion(q), 0.7, 1e-12);
  EXPECT_TRUE(std::isnan(yawOfQuaternion({0.0, 0.0, 0.0, 0.0})));
  // The default (identity) quaternion is yaw 0.
  EXPECT_EQ(yawOfQuaternion(Quaternion{}), 0.0);
}

TEST(RosFrames, WrapAngleIsInMinusPiToPi) {
  EXPECT_NEAR(wrapAngle(3 * kPi / 2), -kPi / 2, 1e-12);
  EXPECT_NEAR(wrapAngle(-kPi), kPi, 1e-12);
  EXPECT_NEAR(wrapAngle(7.0), 7.0 - 2 * kPi, 1e-12);
}

TEST(RosFrames, OdometryMapsOntoTheMap) {
  const FrameMap map{{2.0, 1.0, kPi / 2}};
  const Pose2 p = map.toMap({1.0, 0.0, 0.25});
  EXPECT_NEAR(p.x, 2.0, 1e-12);
  EXPECT_NEAR(p.y, 2.0, 1e-12);
  EXPECT_NEAR(p.yaw, kPi / 2 + 0.25, 1e-12);
  const Pose2 back = map.toOdom(p);
  EXPECT_NEAR(back.x, 1.0, 1e-12);
  EXPECT_NEAR(back.y, 0.0, 1e-12);
  EXPECT_NEAR(back.yaw, 0.25, 1e-12);
  // The identity map changes nothing.
  const Pose2 same = FrameMap{}.toMap({3.5, -2.0, 1.0});
  EXPECT_EQ(same.x, 3.5);
  EXPECT_EQ(same.y, -2.0);
}

TEST(RosFrames, VelocityTurnsIntoTheBaseFrame) {
  // Heading +y: moving +y in the map is straight ahead, moving +x is to the base's right (-y).
  const PlanarVelocity ahead = mapToBase({0.0, 1.0}, kPi / 2);
  EXPECT_NEAR(ahead.x, 1.0, 1e-12);
  EXPECT_NEAR(ahead.y, 0.0, 1e-12);
  const PlanarVelocity right = mapToBase({1.0, 0.0}, kPi / 2);
  EXPECT_NEAR(right.x, 0.0, 1e-12);
  EXPECT_NEAR(right.y, -1.0, 1e-12);
  const PlanarVelocity back = baseToMap(right, kPi / 2);
  EXPECT_NEAR(back.x, 1.0, 1e-12);
  EXPECT_NEAR(back.y, 0.0, 1e-12);
}

TEST(RosFrames, ParsesTheOdometryOrigin) {
  std::string error;
  auto map = parseFrameMap("2.5,-1,1.5708", error);
  ASSERT_TRUE(map) << error;
  EXPECT_EQ(map->origin.x, 2.5);
  EXPECT_EQ(map->origin.y, -1.0);
  EXPECT_EQ(map->origin.yaw, 1.5708);
  for (const char* bad : {"", "1,2", "1,2,3,4", "1,,3", "1,2,x", "1,2,nan", "1 ,2,3", "1,2,inf"}) {
    error.clear();
    EXPECT_FALSE(parseFrameMap(bad, error)) << bad;
    EXPECT_NE(error.find("odometry origin"), std::string::npos) << bad;
  }
}

TEST(RosStamp, SecondsRoundTripThroughTime) {
  RosTime t = rosTimeOf(1700000000.25);
  EXPECT_EQ(t.sec, 1700000000);
  EXPECT_EQ(t.nanosec, 250000000u);
  EXPECT_DOUBLE_EQ(secondsOf(t), 1700000000.25);
  // Before the epoch: sec negative, nanosec positive.
  t = rosTimeOf(-1.5);
  EXPECT_EQ(t.sec, -2);
  EXPECT_EQ(t.nanosec, 500000000u);
  EXPECT_EQ(secondsOf(t), -1.5);
  // Rounding up to the next second carries.
  t = rosTimeOf(2.9999999999);
  EXPECT_EQ(t.sec, 3);
  EXPECT_EQ(t.nanosec, 0u);
  EXPECT_TRUE(std::isnan(secondsOf({1, 1000000000u})));
  EXPECT_EQ(rosTimeOf(1e12).sec, 2147483647);
  EXPECT_EQ(rosTimeOf(std::nan("")).sec, -2147483647 - 1);
}

TEST(RosNames, NamespacesFollowRos2Rules) {
  EXPECT_EQ(normaliseNamespace("robot1").name, "/robot1");
  EXPECT_EQ(normaliseNamespace("/robot1").name, "/robot1");
  EXPECT_EQ(normaliseNamespace("/fleet/robot_1").name, "/fleet/robot_1");
  EXPECT_EQ(normaliseNamespace("").name, "/");
  EXPECT_EQ(normaliseNamespace("/").name, "/");
  for (const char* bad : {"robot-1", "/robot1/", "//robot1", "/a//b", "/1robot", "/a/2b", "ro bot",
                          "/robot.1", "~/x"}) {
    const NameResult r = normaliseNamespace(bad);
    EXPECT_FALSE(r.ok()) << bad;
    EXPECT_NE(r.error.find(std::string("'") + bad + "'"), std::string::npos) << r.error;
  }
  EXPECT_FALSE(normaliseNamespace("/" + std::string(245, 'a')).ok());
  EXPECT_TRUE(normaliseNamespace("/" + std::string(244, 'a')).ok());
}

TEST(RosNames, TopicsResolveUnderTheNamespace) {
  EXPECT_EQ(resolveTopic("/robot1", "cmd_vel").name, "/robot1/cmd_vel");
  EXPECT_EQ(resolveTopic("/robot1", "base/cmd_vel").name, "/robot1/base/cmd_vel");
  EXPECT_EQ(resolveTopic("/robot1", "/cmd_vel").name, "/cmd_vel");
  EXPECT_EQ(resolveTopic("/", "odom").name, "/odom");
  EXPECT_EQ(ddsTopicName("/robot1/cmd_vel"), "rt/robot1/cmd_vel");
  for (const char* bad : {"", "/", "cmd vel", "cmd_vel/", "9odom", "a//b", "{node}/x", "~/odom"})
    EXPECT_FALSE(resolveTopic("/robot1", bad).ok()) << bad;
  EXPECT_FALSE(resolveTopic("/" + std::string(240, 'a'), "cmd_vel").ok());
}

TEST(RosNames, FrameIds) {
  EXPECT_FALSE(frameIdError("odom"));
  EXPECT_FALSE(frameIdError("robot1/base_link"));
  EXPECT_FALSE(frameIdError("2d_map"));
  EXPECT_TRUE(frameIdError(""));
  EXPECT_TRUE(frameIdError("/odom"));
  EXPECT_TRUE(frameIdError("base link"));
  EXPECT_TRUE(frameIdError("odom/"));
}

}  // namespace
