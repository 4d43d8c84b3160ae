#include "dds/robot_flags.h"

#include <CLI/CLI.hpp>

namespace corca::dds {

void addRobotFlags(CLI::App& app, RobotFlags& flags) {
  app.add_option("--robot-ns", flags.ns,
                 "With --clock wall: each robot's ROS 2 namespace, {id} standing for the agent "
                 "(its base listens on rt/<ns>/<cmd topic> and reports rt/<ns>/<pose topic>)");
  app.add_option("--cmd-topic", flags.commandTopic,
                 "With --clock wall: the command topic, relative to the namespace unless it "
                 "starts with '/'");
  app.add_option("--cmd-type", flags.commandType,
                 "With --clock wall: the command type, twist (geometry_msgs/Twist) or "
                 "twist_stamped (geometry_msgs/TwistStamped)")
      ->check(CLI::IsMember({"twist", "twist_stamped"}));
  app.add_option("--pose-source", flags.poseSource,
                 "With --clock wall: the pose, odom (nav_msgs/Odometry in the odometry frame) or "
                 "map_pose (geometry_msgs/PoseWithCovarianceStamped in the map frame, as a "
                 "localiser publishes)")
      ->check(CLI::IsMember({"odom", "map_pose"}));
  app.add_option("--pose-topic", flags.poseTopic,
                 "With --clock wall: the pose topic (default: odom, or amcl_pose for map_pose)");
  app.add_option("--base-frame", flags.baseFrame,
                 "With --clock wall: the robot's base frame id (TwistStamped, Odometry's child)");
  app.add_option("--odom-frame", flags.odomFrame, "With --clock wall: the odometry frame id");
  app.add_option("--map-frame", flags.mapFrame, "With --clock wall: the map frame id");
}

std::vector<std::string> robotArgs(const RobotFlags& flags) {
  const RobotFlags defaults;
  std::vector<std::string> args;
  const auto add = [&](const char* name, const std::string& value, const std::string& usual) {
    if (value == usual) return;
    args.push_back(name);
    args.push_back(value);
  };
  add("--robot-ns", flags.ns, defaults.ns);
  add("--cmd-topic", flags.commandTopic, defaults.commandTopic);
  add("--cmd-type", flags.commandType, defaults.commandType);
  add("--pose-source", flags.poseSource, defaults.poseSource);
  add("--pose-topic", flags.poseTopic, defaults.poseTopic);
  add("--base-frame", flags.baseFrame, defaults.baseFrame);
  add("--odom-frame", flags.odomFrame, defaults.odomFrame);
  add("--map-frame", flags.mapFrame, defaults.mapFrame);
  return args;
}

}  // namespace corca::dds
