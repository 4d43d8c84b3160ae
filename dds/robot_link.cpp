#include "dds/robot_link.h"

#include <fastdds/dds/core/status/PublicationMatchedStatus.hpp>
#include <fastdds/dds/core/status/SubscriptionMatchedStatus.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include "common/robot/ros_names.h"
#include "common/robot/stamp.h"
#include "idl/ros2/geometry_msgsPubSubTypes.h"
#include "idl/ros2/nav_msgsPubSubTypes.h"

namespace corca::dds {
namespace {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

// ROS 2's default history depth.
constexpr int kRosDepth = 10;

std::string checkedFrame(const std::string& frame, const char* parameter) {
  if (auto error = robot::frameIdError(frame)) throw BadRobotInterface(parameter, *error);
  return frame;
}

robot::Pose2 pose2Of(const geometry_msgs::msg::dds_::Pose_& pose) {
  const auto& q = pose.orientation();
  return {pose.position().x(), pose.position().y(),
          robot::yawOfQuaternion({q.x(), q.y(), q.z(), q.w()})};
}

double stampOf(const std_msgs::msg::dds_::Header_& header) {
  return robot::secondsOf({header.stamp().sec(), header.stamp().nanosec()});
}

}  // namespace

std::optional<CommandType> commandTypeOf(const std::string& text) {
  if (text == "twist") return CommandType::kTwist;
  if (text == "twist_stamped") return CommandType::kTwistStamped;
  return std::nullopt;
}

std::optional<PoseSource> poseSourceOf(const std::string& text) {
  if (text == "odom") return PoseSource::kOdometry;
  if (text == "map_pose") return PoseSource::kMapPose;
  return std::nullopt;
}

RobotTopics resolveTopics(const RobotInterfaceOptions& options) {
  const robot::NameResult ns = robot::normaliseNamespace(options.ns);
  if (!ns.ok()) throw BadRobotInterface(ns.error);
  const robot::NameResult command = robot::resolveTopic(ns.name, options.command_topic);
  if (!command.ok()) throw BadRobotInterface("command topic", command.error);
  std::string poseTopic = options.pose_topic;
  if (poseTopic.empty())
    poseTopic = options.pose_source == PoseSource::kOdometry ? "odom" : "amcl_pose";
  const robot::NameResult pose = robot::resolveTopic(ns.name, poseTopic);
  if (!pose.ok()) throw BadRobotInterface("pose topic", pose.error);
  checkedFrame(options.base_frame, "base frame");
  checkedFrame(options.odom_frame, "odometry frame");
  checkedFrame(options.map_frame, "map frame");
  return {robot::ddsTopicName(command.name), robot::ddsTopicName(pose.name)};
}

RobotInterfaceOptions interfaceOf(const RobotFlags& flags, std::int32_t id) {
  const auto named = [id](const char* flag, const std::string& pattern) {
    return std::pair<const char*, std::string>{flag, robot::robotNamespace(pattern, id)};
  };
  RobotInterfaceOptions o;
  const auto [nsFlag, ns] = named("--robot-ns", flags.ns);
  const robot::NameResult normal = robot::normaliseNamespace(ns);
  if (!normal.ok()) throw BadRobotInterface(nsFlag, normal.error);
  o.ns = ns;
  const auto type = commandTypeOf(flags.commandType);
  if (!type)
    throw BadRobotInterface("--cmd-type",
                            "'" + flags.commandType + "' is not twist or twist_stamped");
  o.command_type = *type;
  const auto source = poseSourceOf(flags.poseSource);
  if (!source)
    throw BadRobotInterface("--pose-source", "'" + flags.poseSource + "' is not odom or map_pose");
  o.pose_source = *source;
  const auto topic = [&](const char* flag, const std::string& pattern) {
    const auto [name, value] = named(flag, pattern);
    if (value.empty()) return value;
    const robot::NameResult r = robot::resolveTopic(normal.name, value);
    if (!r.ok()) throw BadRobotInterface(name, r.error);
    return value;
  };
  o.command_topic = topic("--cmd-topic", flags.commandTopic);
  o.pose_topic = topic("--pose-topic", flags.poseTopic);
  const auto frame = [&](const char* flag, const std::string& pattern) {
    const auto [name, value] = named(flag, pattern);
    return checkedFrame(value, name);
  };
  o.base_frame = frame("--base-frame", flags.baseFrame);
  o.odom_frame = frame("--odom-frame", flags.odomFrame);
  o.map_frame = frame("--map-frame", flags.mapFrame);
  return o;
}

std::string describeInterface(const RobotInterfaceOptions& options) {
  const RobotTopics topics = resolveTopics(options);
  const char* command = options.command_type == CommandType::kTwist ? "geometry_msgs/Twist"
                                                                    : "geometry_msgs/TwistStamped";
  const char* pose = options.pose_source == PoseSource::kOdometry
                         ? "nav_msgs/Odometry"
                         : "geometry_msgs/PoseWithCovarianceStamped";
  return "commands on " + topics.command + " (" + command + "), pose from " + topics.pose + " (" +
         pose + ")";
}

namespace ros_detail {

fdds::Topic* rosTopic(fdds::DomainParticipant* participant, const std::string& name,
                      fdds::TypeSupport type) {
  // Type objects stay out of discovery, as for corca's own topics (dds/participant.cpp): ROS 2
  // matches by type name, and Fast DDS 2.9 builds them unsafely under concurrent discovery.
  type->auto_fill_type_object(false);
  type->auto_fill_type_information(false);
  if (!participant->find_type(type.get_type_name())) type.register_type(participant);
  if (auto* existing = participant->lookup_topicdescription(name)) {
    auto* topic = dynamic_cast<fdds::Topic*>(existing);
    if (!topic || existing->get_type_name() != type.get_type_name())
      throw std::runtime_error("topic " + name + " exists with type " + existing->get_type_name());
    return topic;
  }
  fdds::Topic* topic =
      participant->create_topic(name, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  if (!topic) throw std::runtime_error("cannot create topic " + name);
  return topic;
}

fdds::DataWriterQos reliableWriterQos() {
  fdds::DataWriterQos qos = fdds::DATAWRITER_QOS_DEFAULT;
  qos.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
  qos.durability().kind = fdds::VOLATILE_DURABILITY_QOS;
  qos.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = kRosDepth;
  // Through the transport, as between machines: no shared-memory segments of its own.
  qos.data_sharing().off();
  return qos;
}

namespace {

fdds::DataReaderQos rosReaderQos(fdds::ReliabilityQosPolicyKind reliability) {
  fdds::DataReaderQos qos = fdds::DATAREADER_QOS_DEFAULT;
  qos.reliability().kind = reliability;
  qos.durability().kind = fdds::VOLATILE_DURABILITY_QOS;
  qos.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = kRosDepth;
  qos.data_sharing().off();
  return qos;
}

}  // namespace

fdds::DataReaderQos reliableReaderQos() {
  return rosReaderQos(fdds::RELIABLE_RELIABILITY_QOS);
}

fdds::DataReaderQos bestEffortReaderQos() {
  return rosReaderQos(fdds::BEST_EFFORT_RELIABILITY_QOS);
}

int matchedReaders(fdds::DataWriter* writer) {
  fdds::PublicationMatchedStatus status;
  writer->get_publication_matched_status(status);
  return status.current_count;
}

int matchedWriters(fdds::DataReader* reader) {
  fdds::SubscriptionMatchedStatus status;
  reader->get_subscription_matched_status(status);
  return status.current_count;
}

}  // namespace ros_detail

RobotLink::RobotLink(fdds::DomainParticipant* participant, const RobotInterfaceOptions& options)
    : options_(options), topics_(resolveTopics(options)), participant_(participant) {
  options_.ns = robot::normaliseNamespace(options.ns).name;
  publisher_ = participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  if (!publisher_ || !subscriber_) throw std::runtime_error("cannot create the robot link");
  fdds::TypeSupport commandType(
      options.command_type == CommandType::kTwist
          ? static_cast<fdds::TopicDataType*>(new geometry_msgs::msg::dds_::Twist_PubSubType())
          : new geometry_msgs::msg::dds_::TwistStamped_PubSubType());
  commandWriter_ = publisher_->create_datawriter(
      ros_detail::rosTopic(participant_, topics_.command, commandType),
      ros_detail::reliableWriterQos());
  fdds::TypeSupport poseType(
      options.pose_source == PoseSource::kOdometry
          ? static_cast<fdds::TopicDataType*>(new nav_msgs::msg::dds_::Odometry_PubSubType())
          : new geometry_msgs::msg::dds_::PoseWithCovarianceStamped_PubSubType());
  poseReader_ =
      subscriber_->create_datareader(ros_detail::rosTopic(participant_, topics_.pose, poseType),
                                     ros_detail::bestEffortReaderQos());
  if (!commandWriter_ || !poseReader_)
    throw std::runtime_error("cannot create the robot link's endpoints on " + topics_.command +
                             " and " + topics_.pose);
}

RobotLink::~RobotLink() {
  if (publisher_) {
    publisher_->delete_contained_entities();
    participant_->delete_publisher(publisher_);
  }
  if (subscriber_) {
    subscriber_->delete_contained_entities();
    participant_->delete_subscriber(subscriber_);
  }
}

void RobotLink::publishCommand(double vx, double vy, double omega, double stamp) {
  geometry_msgs::msg::dds_::Twist_ twist;
  twist.linear().x(vx);
  twist.linear().y(vy);
  twist.angular().z(omega);
  if (options_.command_type == CommandType::kTwist) {
    commandWriter_->write(&twist);
    return;
  }
  geometry_msgs::msg::dds_::TwistStamped_ stamped;
  const robot::RosTime time = robot::rosTimeOf(stamp);
  stamped.header().stamp().sec(time.sec);
  stamped.header().stamp().nanosec(time.nanosec);
  stamped.header().frame_id(options_.base_frame);
  stamped.twist(twist);
  commandWriter_->write(&stamped);
}

std::vector<RobotPose> RobotLink::poll(double now) {
  std::vector<RobotPose> poses;
  fdds::SampleInfo info;
  if (options_.pose_source == PoseSource::kOdometry) {
    nav_msgs::msg::dds_::Odometry_ odom;
    while (poseReader_->take_next_sample(&odom, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      RobotPose p;
      p.pose.pose = options_.odom_to_map.toMap(pose2Of(odom.pose().pose()));
      p.pose.stamp = stampOf(odom.header());
      p.pose.received = now;
      p.vx = odom.twist().twist().linear().x();
      p.vy = odom.twist().twist().linear().y();
      p.omega = odom.twist().twist().angular().z();
      poses.push_back(p);
    }
  } else {
    geometry_msgs::msg::dds_::PoseWithCovarianceStamped_ msg;
    while (poseReader_->take_next_sample(&msg, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      RobotPose p;
      p.pose.pose = pose2Of(msg.pose().pose());
      p.pose.stamp = stampOf(msg.header());
      p.pose.received = now;
      poses.push_back(p);
    }
  }
  if (!poses.empty()) latest_ = poses.back();
  return poses;
}

int RobotLink::matchedCommandReaders() const {
  return ros_detail::matchedReaders(commandWriter_);
}

int RobotLink::matchedPoseWriters() const {
  return ros_detail::matchedWriters(poseReader_);
}

}  // namespace corca::dds
