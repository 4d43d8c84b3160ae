// The robot interface's flags (docs/robot-interface.md, "Parameters"), the same on every program
// that speaks to a robot's base: corca-agent (the robot's side), corca-simhost --clock wall (the
// base's side, for a simulated fleet) and corca launch, which passes them on. Text only, no Fast
// DDS: the values are turned into a RobotInterfaceOptions and checked against ROS 2's name rules
// by dds::interfaceOf (dds/robot_link.h).
#pragma once

#include <string>
#include <vector>

// Declared, not included: most users of these options never see a command line, and CLI11 is
// the costliest header to compile in the tree.
namespace CLI {
class App;
}  // namespace CLI

namespace corca::dds {

// Every name may hold {id}, which stands for the robot's agent id.
struct RobotFlags {
  std::string ns = "robot{id}";  // each robot's namespace, {id} standing for its agent
  std::string commandTopic = "cmd_vel";
  std::string commandType = "twist";  // twist | twist_stamped
  std::string poseSource = "odom";    // odom | map_pose
  std::string poseTopic;              // empty: odom for odometry, amcl_pose for a map pose
  std::string baseFrame = "base_link";
  std::string odomFrame = "odom";
  std::string mapFrame = "map";
  bool operator==(const RobotFlags&) const = default;
};

void addRobotFlags(CLI::App& app, RobotFlags& flags);
// The flags that differ from the defaults, rendered back for a child process.
std::vector<std::string> robotArgs(const RobotFlags& flags);

}  // namespace corca::dds
