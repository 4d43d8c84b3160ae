#include "dds/base_link.h"

#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <limits>

#include "common/robot/stamp.h"
#include "idl/ros2/geometry_msgsPubSubTypes.h"
#include "idl/ros2/nav_msgsPubSubTypes.h"

namespace corca::dds {
namespace {

namespace fdds = eprosima::fastdds::dds;
namespace gm = geometry_msgs::msg::dds_;

void setHeader(std_msgs::msg::dds_::Header_& header, double stamp, const std::string& frame) {
  const robot::RosTime time = robot::rosTimeOf(stamp);
  header.stamp().sec(time.sec);
  header.stamp().nanosec(time.nanosec);
  header.frame_id(frame);
}

void setPose(gm::Pose_& out, const robot::Pose2& pose) {
  out.position().x(pose.x);
  out.position().y(pose.y);
  out.position().z(0.0);
  const robot::Quaternion q = robot::quaternionOfYaw(pose.yaw);
  out.orientation().x(q.x);
  out.orientation().y(q.y);
  out.orientation().z(q.z);
  out.orientation().w(q.w);
}

BaseCommand commandOf(const gm::Twist_& twist, double stamp, double now) {
  return {twist.linear().x(), twist.linear().y(), twist.angular().z(), stamp, now};
}

}  // namespace

BaseLink::BaseLink(fdds::DomainParticipant* participant, const RobotInterfaceOptions& options)
    : options_(options), topics_(resolveTopics(options)), participant_(participant) {
  publisher_ = participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  if (!publisher_ || !subscriber_) throw std::runtime_error("cannot create the base link");
  fdds::TypeSupport commandType(options.command_type == CommandType::kTwist
                                    ? static_cast<fdds::TopicDataType*>(new gm::Twist_PubSubType())
                                    : new gm::TwistStamped_PubSubType());
  commandReader_ = subscriber_->create_datareader(
      ros_detail::rosTopic(participant_, topics_.command, commandType),
      ros_detail::reliableReaderQos());
  fdds::TypeSupport poseType(
      options.pose_source == PoseSource::kOdometry
          ? static_cast<fdds::TopicDataType*>(new nav_msgs::msg::dds_::Odometry_PubSubType())
          : new gm::PoseWithCovarianceStamped_PubSubType());
  poseWriter_ = publisher_->create_datawriter(
      ros_detail::rosTopic(participant_, topics_.pose, poseType), ros_detail::reliableWriterQos());
  if (!commandReader_ || !poseWriter_)
    throw std::runtime_error("cannot create the base link's endpoints on " + topics_.command +
                             " and " + topics_.pose);
}

BaseLink::~BaseLink() {
  if (publisher_) {
    publisher_->delete_contained_entities();
    participant_->delete_publisher(publisher_);
  }
  if (subscriber_) {
    subscriber_->delete_contained_entities();
    participant_->delete_subscriber(subscriber_);
  }
}

std::vector<BaseCommand> BaseLink::poll(double now) {
  using eprosima::fastrtps::types::ReturnCode_t;
  std::vector<BaseCommand> commands;
  fdds::SampleInfo info;
  if (options_.command_type == CommandType::kTwist) {
    gm::Twist_ twist;
    while (commandReader_->take_next_sample(&twist, &info) == ReturnCode_t::RETCODE_OK)
      if (info.valid_data)
        commands.push_back(commandOf(twist, std::numeric_limits<double>::quiet_NaN(), now));
  } else {
    gm::TwistStamped_ stamped;
    while (commandReader_->take_next_sample(&stamped, &info) == ReturnCode_t::RETCODE_OK)
      if (info.valid_data)
        commands.push_back(commandOf(
            stamped.twist(),
            robot::secondsOf({stamped.header().stamp().sec(), stamped.header().stamp().nanosec()}),
            now));
  }
  return commands;
}

void BaseLink::publishPose(const robot::Pose2& inOdom, double vx, double vy, double omega,
                           double stamp) {
  if (options_.pose_source == PoseSource::kMapPose) {
    gm::PoseWithCovarianceStamped_ msg;
    setHeader(msg.header(), stamp, options_.map_frame);
    setPose(msg.pose().pose(), options_.odom_to_map.toMap(inOdom));
    poseWriter_->write(&msg);
    return;
  }
  nav_msgs::msg::dds_::Odometry_ odom;
  setHeader(odom.header(), stamp, options_.odom_frame);
  odom.child_frame_id(options_.base_frame);
  setPose(odom.pose().pose(), inOdom);
  odom.twist().twist().linear().x(vx);
  odom.twist().twist().linear().y(vy);
  odom.twist().twist().angular().z(omega);
  poseWriter_->write(&odom);
}

int BaseLink::matchedCommandWriters() const {
  return ros_detail::matchedWriters(commandReader_);
}

int BaseLink::matchedPoseReaders() const {
  return ros_detail::matchedReaders(poseWriter_);
}

}  // namespace corca::dds
