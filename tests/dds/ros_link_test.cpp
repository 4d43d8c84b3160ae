// RobotLink and BaseLink over real Fast DDS (two participants of one process on loopback, DDS
// domain 141, a namespace per test so that ctest -j may run them side by side): commands reach the
// base with ROS 2's topic names, the base's odometry or map pose comes back on the map frame, and
// bad names are refused naming them.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <functional>
#include <thread>

#include "dds/base_link.h"
#include "dds/participant.h"

namespace {

using corca::dds::BadRobotInterface;
using corca::dds::BaseLink;
using corca::dds::CommandType;
using corca::dds::Participant;
using corca::dds::PoseSource;
using corca::dds::RobotInterfaceOptions;
using corca::dds::RobotLink;

constexpr int kDomain = 141;

corca::dds::BusOptions bus(const char* name) {
  corca::dds::BusOptions options;
  options.domain = kDomain;
  options.name = name;
  return options;
}

// Polls `done` every 10 ms for up to 10 s (discovery on a loaded machine takes seconds).
bool eventually(const std::function<bool()>& done) {
  for (int i = 0; i < 1000; ++i) {
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return done();
}

TEST(RosLink, TopicNamesFollowRos2) {
  RobotInterfaceOptions options;
  options.ns = "robot7";
  auto topics = corca::dds::resolveTopics(options);
  EXPECT_EQ(topics.command, "rt/robot7/cmd_vel");
  EXPECT_EQ(topics.pose, "rt/robot7/odom");
  options.pose_source = PoseSource::kMapPose;
  options.command_topic = "/fleet/cmd";
  topics = corca::dds::resolveTopics(options);
  EXPECT_EQ(topics.command, "rt/fleet/cmd");
  EXPECT_EQ(topics.pose, "rt/robot7/amcl_pose");
}

TEST(RosLink, BadNamesAndFramesAreRefusedNamingThem) {
  const auto refused = [](RobotInterfaceOptions options, const std::string& named) {
    try {
      corca::dds::resolveTopics(options);
    } catch (const BadRobotInterface& e) {
      EXPECT_NE(std::string(e.what()).find(named), std::string::npos) << e.what();
      return true;
    }
    return false;
  };
  RobotInterfaceOptions options;
  options.ns = "robot-1";
  EXPECT_TRUE(refused(options, "robot-1"));
  options = {};
  options.command_topic = "cmd vel";
  EXPECT_TRUE(refused(options, "command topic"));
  options = {};
  options.pose_topic = "2odom";
  EXPECT_TRUE(refused(options, "pose topic"));
  options = {};
  options.base_frame = "/base_link";
  EXPECT_TRUE(refused(options, "base frame"));
  options = {};
  options.odom_frame = "";
  EXPECT_TRUE(refused(options, "odometry frame"));
}

void commandsAndOdometryRoundTrip(const char* ns, CommandType commandType, PoseSource source) {
  Participant agentSide(bus("ros-link-agent"));
  Participant baseSide(bus("ros-link-base"));
  RobotInterfaceOptions options;
  options.ns = ns;
  options.command_type = commandType;
  options.pose_source = source;
  options.odom_to_map = {{10.0, 5.0, M_PI / 2}};
  RobotLink robot(agentSide.domainParticipant(), options);
  BaseLink base(baseSide.domainParticipant(), options);
  ASSERT_TRUE(eventually([&] {
    return robot.matchedCommandReaders() == 1 && robot.matchedPoseWriters() == 1 &&
           base.matchedCommandWriters() == 1 && base.matchedPoseReaders() == 1;
  }));

  robot.publishCommand(0.5, -0.1, 0.25, 1700000000.5);
  std::vector<corca::dds::BaseCommand> commands;
  ASSERT_TRUE(eventually([&] {
    for (auto& c : base.poll(42.0)) commands.push_back(c);
    return !commands.empty();
  }));
  ASSERT_EQ(commands.size(), 1u);
  EXPECT_EQ(commands[0].vx, 0.5);
  EXPECT_EQ(commands[0].vy, -0.1);
  EXPECT_EQ(commands[0].omega, 0.25);
  EXPECT_EQ(commands[0].received, 42.0);
  if (commandType == CommandType::kTwistStamped)
    EXPECT_DOUBLE_EQ(commands[0].stamp, 1700000000.5);
  else
    EXPECT_TRUE(std::isnan(commands[0].stamp));

  // One metre ahead in odom, heading 0.3: on the map, rotated a quarter turn about (10, 5).
  // Best effort may drop a sample: publish until one arrives.
  std::vector<corca::dds::RobotPose> poses;
  ASSERT_TRUE(eventually([&] {
    base.publishPose({1.0, 0.0, 0.3}, 0.5, -0.1, 0.25, 100.25);
    for (auto& p : robot.poll(7.0)) poses.push_back(p);
    return !poses.empty();
  }));
  const auto& p = poses.back();
  EXPECT_NEAR(p.pose.pose.x, 10.0, 1e-12);
  EXPECT_NEAR(p.pose.pose.y, 6.0, 1e-12);
  EXPECT_NEAR(p.pose.pose.yaw, M_PI / 2 + 0.3, 1e-12);
  EXPECT_DOUBLE_EQ(p.pose.stamp, 100.25);
  EXPECT_EQ(p.pose.received, 7.0);
  if (source == PoseSource::kOdometry) {
    EXPECT_EQ(p.vx, 0.5);
    EXPECT_EQ(p.omega, 0.25);
  }
  ASSERT_TRUE(robot.latestPose());
  EXPECT_EQ(robot.latestPose()->pose.stamp, p.pose.stamp);
}

TEST(RosLink, TwistCommandsAndOdometry) {
  commandsAndOdometryRoundTrip("/robot3", CommandType::kTwist, PoseSource::kOdometry);
}

TEST(RosLink, TwistStampedCommandsAndAMapPose) {
  commandsAndOdometryRoundTrip("/robot5", CommandType::kTwistStamped, PoseSource::kMapPose);
}

TEST(RosLink, DifferentCommandTypesDoNotMatch) {
  // A Twist writer and a TwistStamped reader on one topic: DDS refuses the pair by type name, as
  // a ROS 2 driver would refuse a command of the wrong type.
  Participant agentSide(bus("ros-link-agent-2"));
  Participant baseSide(bus("ros-link-base-2"));
  RobotInterfaceOptions agent;
  agent.ns = "/robot4";
  RobotInterfaceOptions driver = agent;
  driver.command_type = CommandType::kTwistStamped;
  RobotLink robot(agentSide.domainParticipant(), agent);
  BaseLink base(baseSide.domainParticipant(), driver);
  ASSERT_TRUE(eventually([&] { return robot.matchedPoseWriters() == 1; }));
  EXPECT_EQ(robot.matchedCommandReaders(), 0);
  EXPECT_EQ(base.matchedCommandWriters(), 0);
}

}  // namespace
