// The Fast DDS side of the interoperation test (issue 21 item 5; docs/robot-interface.md
// "Another DDS"): an agent's RobotLink commands one robot's base, which another middleware plays
// (tests/interop/cyclone_base.c on Cyclone DDS), and checks that the odometry that comes back
// moves as commanded: first a turn on the spot, then a translation in the base frame.
//
// Exits 0 when both motions come back within tolerance, 1 when they do not, 2 on bad flags (a
// namespace, topic, frame or odometry origin that does not parse: one line naming it), 4 when no
// base answers within --wait-s. Against a real robot it moves the robot: about 0.8 m and a
// quarter turn and a bit with the defaults.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <thread>

#include "common/robot/frames.h"
#include "common/robot/pose_filter.h"
#include "common/robot/pose_log.h"
#include "dds/bus_flags.h"
#include "dds/participant.h"
#include "dds/robot_link.h"

namespace {

using Clock = std::chrono::steady_clock;

double wallSeconds() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

struct Check {
  corca::dds::RobotLink& link;
  corca::robot::PoseFilter filter;
  std::string robot;

  // Feeds every new pose to the filter, logging what common/robot/pose_log.h says to.
  void poll() {
    for (const auto& pose : link.poll(wallSeconds())) {
      if (auto line = corca::robot::poseWarning(robot, filter.offer(pose.pose)))
        std::fprintf(stderr, "%s\n", line->c_str());
    }
  }

  // Commands (vx, vy, omega) at 10 Hz for `seconds`, then zero until the base has stopped.
  void drive(double vx, double vy, double omega, double seconds) {
    const auto start = Clock::now();
    auto next = start;
    while (Clock::now() - start < std::chrono::duration<double>(seconds)) {
      link.publishCommand(vx, vy, omega, wallSeconds());
      next += std::chrono::milliseconds(100);
      while (Clock::now() < next) {
        poll();
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
      }
    }
    for (int i = 0; i < 10; ++i) {
      link.publishCommand(0.0, 0.0, 0.0, wallSeconds());
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      poll();
    }
  }
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Commands a robot base over ROS 2's topics and checks its odometry"};
  corca::dds::RobotInterfaceOptions options;
  corca::dds::ProcessFlags flags;
  flags.bus.name = "corca-ros-interop";
  std::string origin = "0,0,0";
  std::string commandType = "twist";
  std::string poseSource = "odom";
  double speed = 0.4;
  double turn = 0.8;
  double seconds = 2.0;
  app.add_option("--ns", options.ns, "the robot's ROS 2 namespace")->required();
  app.add_option("--cmd-topic", options.command_topic, "command topic (relative to --ns)");
  app.add_option("--cmd-type", commandType, "twist or twist_stamped");
  app.add_option("--pose-source", poseSource, "odom (nav_msgs/Odometry) or map_pose");
  app.add_option("--pose-topic", options.pose_topic, "pose topic (default odom or amcl_pose)");
  app.add_option("--base-frame", options.base_frame, "frame id of stamped commands");
  app.add_option("--odom-origin", origin, "the odometry origin in the map: x,y,yaw");
  app.add_option("--speed", speed, "m/s of the translation (ahead and left, each half)");
  app.add_option("--turn", turn, "rad/s of the turn");
  app.add_option("--seconds", seconds, "length of each motion");
  // --domain, --transport, --dds-profile, --lease-s, --wait-s (for the base), --log-level.
  corca::dds::addProcessFlags(app, flags);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  const auto usage = [](const std::string& line) {
    std::fprintf(stderr, "ros_interop_check: %s\n", line.c_str());
    return 2;
  };
  std::string error;
  const auto map = corca::robot::parseFrameMap(origin, error);
  if (!map) return usage(error);
  options.odom_to_map = *map;
  const auto type = corca::dds::commandTypeOf(commandType);
  if (!type) return usage("--cmd-type '" + commandType + "' is not twist or twist_stamped");
  options.command_type = *type;
  const auto source = corca::dds::poseSourceOf(poseSource);
  if (!source) return usage("--pose-source '" + poseSource + "' is not odom or map_pose");
  options.pose_source = *source;
  const double timeout = flags.waitSeconds;
  try {
    corca::dds::resolveTopics(options);  // bad names and frames before joining DDS
  } catch (const corca::dds::BadRobotInterface& e) {
    return usage(e.what());
  }

  try {
    corca::dds::Participant participant(flags.bus);
    corca::dds::RobotLink link(participant.domainParticipant(), options);
    corca::robot::PoseFilterParams filterParams;
    filterParams.max_speed = 2.0 * speed + 0.5;
    Check check{link, corca::robot::PoseFilter(filterParams), options.ns};

    const auto deadline = Clock::now() + std::chrono::duration<double>(timeout);
    while (Clock::now() < deadline && (link.matchedCommandReaders() == 0 || !check.filter.pose())) {
      check.poll();
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    if (link.matchedCommandReaders() == 0 || !check.filter.pose()) {
      std::fprintf(stderr, "ros_interop_check: no base on %s / %s within %.0f s\n",
                   link.topics().command.c_str(), link.topics().pose.c_str(), timeout);
      return 4;
    }
    std::printf("matched %s and %s\n", link.topics().command.c_str(), link.topics().pose.c_str());

    // Turn on the spot first, so that the translation after it shows the base takes its command
    // in its own frame, not in the odometry's.
    const auto start = check.filter.pose()->pose;
    check.drive(0.0, 0.0, turn, seconds);
    const auto turned = check.filter.pose()->pose;
    const double dyaw = corca::robot::wrapAngle(turned.yaw - start.yaw);
    const double yawMiss = std::abs(corca::robot::wrapAngle(dyaw - turn * seconds));
    const double drift = std::hypot(turned.x - start.x, turned.y - start.y);
    std::printf("turn: %.3f rad, commanded %.3f, off by %.3f rad, drifted %.3f m\n", dyaw,
                turn * seconds, yawMiss, drift);

    // Translation: half the speed ahead, half to the left, in the base frame.
    const auto before = turned;
    const double vx = speed * std::sqrt(0.5);
    const double vy = speed * std::sqrt(0.5);
    check.drive(vx, vy, 0.0, seconds);
    const auto moved = check.filter.pose()->pose;
    const corca::robot::PlanarVelocity inMap =
        corca::robot::baseToMap({vx * seconds, vy * seconds}, before.yaw);
    const double dx = moved.x - before.x;
    const double dy = moved.y - before.y;
    const double miss = std::hypot(dx - inMap.x, dy - inMap.y);
    std::printf("translation: moved (%.3f, %.3f), commanded (%.3f, %.3f), off by %.3f m\n", dx, dy,
                inMap.x, inMap.y, miss);

    using corca::robot::PoseVerdict;
    std::printf("%s\n", corca::robot::poseSummary(check.robot, check.filter).c_str());
    // Commands and odometry each cross a process boundary and the base integrates at 50 Hz:
    // allow 0.15 s of motion either way, plus 10 %.
    const double distance = speed * seconds;
    const bool ok = miss <= 0.15 * speed + 0.1 * distance &&
                    yawMiss <= 0.15 * turn + 0.1 * turn * seconds && drift <= 0.05 &&
                    check.filter.count(PoseVerdict::kJump) == 0;
    std::printf("%s\n", ok ? "PASS" : "FAIL");
    return ok ? 0 : 1;
  } catch (const corca::dds::BadRobotInterface& e) {
    std::fprintf(stderr, "ros_interop_check: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ros_interop_check: %s\n", e.what());
    return 4;
  }
}
