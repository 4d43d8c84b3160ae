#include "agent/agent_conf.h"

#include "common/robot/ros_names.h"
#include "io/proto/deploy.pb.h"

namespace corca::agent {

void addAgentConfFlags(CLI::App& app, AgentOptions& options, AgentConfFlags& flags) {
  dds::addConfFlags(app, flags.conf);
  app.add_option("--pose-topic", options.robot.pose_topic,
                 "With --clock wall: the robot's pose topic, relative to its namespace (default "
                 "odom, or amcl_pose for --pose-source map_pose)");
  app.add_option("--command-topic", options.robot.command_topic,
                 "With --clock wall: the robot's velocity command topic (cmd_vel)");
  app.add_option("--pose-source", flags.poseSource,
                 "With --clock wall: odom (nav_msgs/Odometry) or map_pose "
                 "(geometry_msgs/PoseWithCovarianceStamped on the map frame)")
      ->check(CLI::IsMember({"odom", "map_pose"}));
  app.add_option("--command-type", flags.commandType,
                 "With --clock wall: twist (geometry_msgs/Twist) or twist_stamped")
      ->check(CLI::IsMember({"twist", "twist_stamped"}));
}

std::optional<int> parseAgentCommandLine(CLI::App& app, int argc, char** argv,
                                         AgentOptions& options, AgentConfFlags& flags) {
  proto::AgentConf conf;
  const std::string why =
      "is the plan's, which is authoritative (the coordinator's setup carries it): remove it "
      "from the conf";
  dds::ConfRules rules{
      "corca-agent",
      &conf,
      {{"radius", why}, {"max_speed", why}, {"speed", why}},
      [&](const dds::ConfFile& file) {
        // Names ROS 2 would refuse, here before any DDS, at the conf's line.
        const auto ns = robot::normaliseNamespace(robot::robotNamespace(options.robotNamespace, 0));
        if (file.has("robot_ns") && !ns.ok()) file.fail("robot_ns", ns.error);
        for (const auto& [key, topic] : {std::pair{"pose_topic", options.robot.pose_topic},
                                         std::pair{"command_topic", options.robot.command_topic}}) {
          if (!file.has(key) || !ns.ok()) continue;
          const auto resolved = robot::resolveTopic(ns.name, topic);
          if (!resolved.ok()) file.fail(key, resolved.error);
        }
      }};
  const auto code = dds::parseWithConf(app, argc, argv, flags.conf, rules);
  if (code) return code;
  options.robot.pose_source = *dds::poseSourceOf(flags.poseSource);
  options.robot.command_type = *dds::commandTypeOf(flags.commandType);
  return std::nullopt;
}

}  // namespace corca::agent
