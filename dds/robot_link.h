// A robot's base in ROS 2's conventions, with no ROS installed (issue 21 item 2;
// docs/robot-interface.md): the DDS topics, types and QoS a ROS 2 driver uses, over the
// process's one Fast DDS participant.
//   RobotLink (the agent's side): commands on rt/<ns>/<cmd_vel> as geometry_msgs/Twist or
//     TwistStamped in the base frame (reliable, volatile, keep last 10); the robot's pose from
//     rt/<ns>/odom (nav_msgs/Odometry, mapped from the odometry frame onto the map) or a
//     map-frame geometry_msgs/PoseWithCovarianceStamped (e.g. rt/<ns>/amcl_pose), best effort,
//     volatile, keep last 10.
//   BaseLink (dds/base_link.h) is the other side: what a robot's driver does.
#pragma once

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/robot/frames.h"
#include "common/robot/pose_filter.h"
#include "dds/robot_flags.h"

namespace corca::dds {

enum class CommandType { kTwist, kTwistStamped };
enum class PoseSource { kOdometry, kMapPose };

// "twist" / "twist_stamped", "odom" / "map_pose"; nullopt for anything else.
std::optional<CommandType> commandTypeOf(const std::string& text);
std::optional<PoseSource> poseSourceOf(const std::string& text);

// One robot's interface, the same on both sides.
struct RobotInterfaceOptions {
  std::string ns = "/";                   // ROS 2 namespace; "robot1" means "/robot1"
  std::string command_topic = "cmd_vel";  // relative to ns unless it starts with '/'
  CommandType command_type = CommandType::kTwist;
  PoseSource pose_source = PoseSource::kOdometry;
  std::string pose_topic;                // empty: "odom" for odometry, "amcl_pose" for a map pose
  std::string base_frame = "base_link";  // TwistStamped's and Odometry's child frame id
  std::string odom_frame = "odom";       // Odometry's header frame id
  std::string map_frame = "map";         // a map pose's header frame id
  robot::FrameMap odom_to_map;           // the odometry origin in the map frame
};

// Raised for a namespace, topic or frame that ROS 2 would refuse; what() is one line naming it.
class BadRobotInterface : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
  // "<parameter>: <problem>"; parameter() and problem() give the two parts.
  BadRobotInterface(const std::string& parameter, const std::string& problem)
      : std::invalid_argument(parameter + ": " + problem),
        parameter_(parameter),
        problem_(problem) {}
  // The parameter (a flag such as "--cmd-topic" where interfaceOf checked it); empty when the
  // message names none.
  const std::string& parameter() const { return parameter_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string parameter_;
  std::string problem_;
};

// The interface's DDS topic names ("rt/robot1/cmd_vel"); throws BadRobotInterface.
struct RobotTopics {
  std::string command;
  std::string pose;
};
RobotTopics resolveTopics(const RobotInterfaceOptions& options);

// Robot `id`'s interface from the flags (every {id} in a name replaced by `id`), checked
// as resolveTopics checks it: throws BadRobotInterface naming the flag's value. The odometry
// origin is left to the caller.
RobotInterfaceOptions interfaceOf(const RobotFlags& flags, std::int32_t id);
// For logs: "commands on rt/robot1/cmd_vel (geometry_msgs/Twist), pose from rt/robot1/odom
// (nav_msgs/Odometry)".
std::string describeInterface(const RobotInterfaceOptions& options);

// A pose as the robot reported it, on the map frame.
struct RobotPose {
  robot::StampedPose pose;  // map frame; stamp from the header, received from the poll's `now`
  // The base's velocity in its own frame as Odometry reports it (zero for a map pose).
  double vx = 0.0;
  double vy = 0.0;
  double omega = 0.0;
};

class RobotLink {
 public:
  // Throws BadRobotInterface for bad names, std::runtime_error when DDS refuses an endpoint.
  RobotLink(eprosima::fastdds::dds::DomainParticipant* participant,
            const RobotInterfaceOptions& options);
  ~RobotLink();
  RobotLink(const RobotLink&) = delete;
  RobotLink& operator=(const RobotLink&) = delete;

  // A velocity in the base frame (m/s, m/s, rad/s) stamped `stamp` (seconds, the robot's time
  // base; only TwistStamped carries it). Twist has no frame: the base's is what ROS 2 drivers
  // expect on cmd_vel.
  void publishCommand(double vx, double vy, double omega, double stamp);

  // Every pose received since the last poll, oldest first, on the map frame, each given the
  // receive time `now` (the caller's clock). No thread: the agent polls once a cycle.
  std::vector<RobotPose> poll(double now);
  // The newest pose any poll returned.
  const std::optional<RobotPose>& latestPose() const { return latest_; }

  const RobotTopics& topics() const { return topics_; }
  // How many readers of the commands / writers of the pose DDS has matched.
  int matchedCommandReaders() const;
  int matchedPoseWriters() const;

 private:
  RobotInterfaceOptions options_;
  RobotTopics topics_;
  eprosima::fastdds::dds::DomainParticipant* participant_;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  eprosima::fastdds::dds::DataWriter* commandWriter_ = nullptr;
  eprosima::fastdds::dds::DataReader* poseReader_ = nullptr;
  std::optional<RobotPose> latest_;
};

namespace ros_detail {

// The topic `name` of `type` on `participant`, created or (when another link of the process
// made it) found; the type registered once.
eprosima::fastdds::dds::Topic* rosTopic(eprosima::fastdds::dds::DomainParticipant* participant,
                                        const std::string& name,
                                        eprosima::fastdds::dds::TypeSupport type);
// Reliable, volatile, keep last 10: ROS 2's default QoS (commands and what a driver publishes).
eprosima::fastdds::dds::DataWriterQos reliableWriterQos();
eprosima::fastdds::dds::DataReaderQos reliableReaderQos();
// Best effort, volatile, keep last 10: ROS 2's sensor-data QoS, which matches a writer of
// either reliability.
eprosima::fastdds::dds::DataReaderQos bestEffortReaderQos();
int matchedReaders(eprosima::fastdds::dds::DataWriter* writer);
int matchedWriters(eprosima::fastdds::dds::DataReader* reader);

}  // namespace ros_detail
}  // namespace corca::dds
