// The base's side of a robot's ROS 2 interface (issue 21 items 2 and 4; docs/robot-interface.md):
// what a ROS 2 robot driver does, for a real-time world that plays every robot's base. It reads
// the robot's commands (Twist or TwistStamped, reliable, volatile, keep last 10, ROS 2's default)
// and publishes its pose as nav_msgs/Odometry (header frame "odom", child "base_link", or the
// options' frames) or as a map-frame PoseWithCovarianceStamped, reliable and volatile as a
// driver's default publisher is; the agent's best-effort reader matches it.
#pragma once

#include <vector>

#include "dds/robot_link.h"

namespace corca::dds {

// A command as the base received it, in its own frame.
struct BaseCommand {
  double vx = 0.0;
  double vy = 0.0;
  double omega = 0.0;
  double stamp = 0.0;  // TwistStamped's header stamp (s); NaN for a plain Twist
  double received = 0.0;
};

class BaseLink {
 public:
  // Throws BadRobotInterface for bad names, std::runtime_error when DDS refuses an endpoint.
  BaseLink(eprosima::fastdds::dds::DomainParticipant* participant,
           const RobotInterfaceOptions& options);
  ~BaseLink();
  BaseLink(const BaseLink&) = delete;
  BaseLink& operator=(const BaseLink&) = delete;

  // Every command received since the last poll, oldest first, with the receive time `now`.
  std::vector<BaseCommand> poll(double now);

  // The base's pose in the odometry frame and its velocity in its own frame, stamped `stamp`
  // (s). With PoseSource::kMapPose the pose is mapped onto the map (options' odom_to_map) and
  // published as PoseWithCovarianceStamped; the velocity is then not sent.
  void publishPose(const robot::Pose2& inOdom, double vx, double vy, double omega, double stamp);

  const RobotTopics& topics() const { return topics_; }
  int matchedCommandWriters() const;
  int matchedPoseReaders() const;

 private:
  RobotInterfaceOptions options_;
  RobotTopics topics_;
  eprosima::fastdds::dds::DomainParticipant* participant_;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  eprosima::fastdds::dds::DataReader* commandReader_ = nullptr;
  eprosima::fastdds::dds::DataWriter* poseWriter_ = nullptr;
};

}  // namespace corca::dds
