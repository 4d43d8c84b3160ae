// The ROS 2 message types of idl/ros2 carry ROS 2's DDS type names and CDR layout exactly
// (docs/robot-interface.md "Types"): a ROS 2 node matches a topic by its type name and reads the
// bytes by the layout, so both are checked on known samples.
#include <fastrtps/rtps/common/SerializedPayload.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <string>

#include "idl/ros2/geometry_msgsPubSubTypes.h"
#include "idl/ros2/nav_msgsPubSubTypes.h"

namespace {

using eprosima::fastrtps::rtps::SerializedPayload_t;
namespace gm = geometry_msgs::msg::dds_;
namespace nm = nav_msgs::msg::dds_;

// The little-endian double at byte `offset` of the payload (after the 4-byte encapsulation).
double doubleAt(const SerializedPayload_t& payload, std::size_t offset) {
  double value = 0.0;
  std::memcpy(&value, payload.data + 4 + offset, sizeof value);
  return value;
}

std::uint32_t u32At(const SerializedPayload_t& payload, std::size_t offset) {
  std::uint32_t value = 0;
  std::memcpy(&value, payload.data + 4 + offset, sizeof value);
  return value;
}

// A payload as large as the type's serialised size of `message`, holding it.
template <class PubSub, class Message>
void serialise(Message message, SerializedPayload_t& payload) {
  PubSub type;
  payload.reserve(type.getSerializedSizeProvider(&message)());
  ASSERT_TRUE(type.serialize(&message, &payload));
}

TEST(RosIdl, TypeNamesAreRos2s) {
  EXPECT_EQ(std::string(gm::Twist_PubSubType().getName()), "geometry_msgs::msg::dds_::Twist_");
  EXPECT_EQ(std::string(gm::TwistStamped_PubSubType().getName()),
            "geometry_msgs::msg::dds_::TwistStamped_");
  EXPECT_EQ(std::string(gm::PoseWithCovarianceStamped_PubSubType().getName()),
            "geometry_msgs::msg::dds_::PoseWithCovarianceStamped_");
  EXPECT_EQ(std::string(nm::Odometry_PubSubType().getName()), "nav_msgs::msg::dds_::Odometry_");
  // ROS 2 messages have no key: one instance per topic.
  EXPECT_FALSE(gm::Twist_PubSubType().m_isGetKeyDefined);
  EXPECT_FALSE(nm::Odometry_PubSubType().m_isGetKeyDefined);
}

TEST(RosIdl, TwistIsSixLittleEndianDoubles) {
  gm::Twist_ twist;
  twist.linear().x(0.5);
  twist.linear().y(-0.25);
  twist.angular().z(1.5);
  SerializedPayload_t payload;
  serialise<gm::Twist_PubSubType>(twist, payload);
  ASSERT_EQ(payload.length, 4u + 48u);
  // Encapsulation: plain CDR, little endian (0x0001), no options.
  EXPECT_EQ(payload.data[0], 0x00);
  EXPECT_EQ(payload.data[1], 0x01);
  EXPECT_EQ(payload.data[2], 0x00);
  EXPECT_EQ(payload.data[3], 0x00);
  EXPECT_EQ(doubleAt(payload, 0), 0.5);
  EXPECT_EQ(doubleAt(payload, 8), -0.25);
  EXPECT_EQ(doubleAt(payload, 16), 0.0);
  EXPECT_EQ(doubleAt(payload, 40), 1.5);
}

TEST(RosIdl, TwistStampedHasTheHeaderFirst) {
  gm::TwistStamped_ msg;
  msg.header().stamp().sec(1700000000);
  msg.header().stamp().nanosec(250000000);
  msg.header().frame_id("base_link");
  msg.twist().linear().x(0.75);
  SerializedPayload_t payload;
  serialise<gm::TwistStamped_PubSubType>(msg, payload);
  // sec, nanosec, string length 10 with its NUL, 10 bytes (to 22), padding to 8: the twist at 24.
  EXPECT_EQ(u32At(payload, 0), 1700000000u);
  EXPECT_EQ(u32At(payload, 4), 250000000u);
  EXPECT_EQ(u32At(payload, 8), 10u);
  EXPECT_EQ(std::string(reinterpret_cast<const char*>(payload.data + 4 + 12)), "base_link");
  EXPECT_EQ(doubleAt(payload, 24), 0.75);
  EXPECT_EQ(payload.length, 4u + 24u + 48u);
}

TEST(RosIdl, OdometryLayoutAndRoundTrip) {
  nm::Odometry_ odom;
  odom.header().stamp().sec(12);
  odom.header().stamp().nanosec(5);
  odom.header().frame_id("odom");
  odom.child_frame_id("base_link");
  odom.pose().pose().position().x(3.25);
  odom.pose().pose().orientation().w(1.0);
  odom.pose().covariance()[35] = 0.01;
  odom.twist().twist().linear().x(0.4);
  odom.twist().covariance()[0] = 0.02;
  SerializedPayload_t payload;
  serialise<nm::Odometry_PubSubType>(odom, payload);
  // Header 8 + "odom" (4 + 5) = 17, child frame at 20 (4 + 10) = 34, pose at 40: position 24,
  // orientation 32, covariance 288; twist at 384: 48 and covariance 288; 720 in all.
  ASSERT_EQ(payload.length, 4u + 720u);
  EXPECT_EQ(u32At(payload, 8), 5u);
  EXPECT_EQ(u32At(payload, 20), 10u);
  EXPECT_EQ(doubleAt(payload, 40), 3.25);
  EXPECT_EQ(doubleAt(payload, 88), 1.0);            // orientation.w
  EXPECT_EQ(doubleAt(payload, 96 + 35 * 8), 0.01);  // pose covariance[35]
  EXPECT_EQ(doubleAt(payload, 384), 0.4);           // twist.linear.x
  EXPECT_EQ(doubleAt(payload, 432), 0.02);          // twist covariance[0]

  nm::Odometry_PubSubType type;
  nm::Odometry_ out;
  ASSERT_TRUE(type.deserialize(&payload, &out));
  EXPECT_EQ(out.header().frame_id(), "odom");
  EXPECT_EQ(out.child_frame_id(), "base_link");
  EXPECT_EQ(out.header().stamp().nanosec(), 5u);
  EXPECT_EQ(out.pose().pose().position().x(), 3.25);
  EXPECT_EQ(out.twist().covariance()[0], 0.02);
}

TEST(RosIdl, PoseWithCovarianceStampedLayout) {
  gm::PoseWithCovarianceStamped_ msg;
  msg.header().frame_id("map");
  msg.pose().pose().position().y(-7.5);
  SerializedPayload_t payload;
  serialise<gm::PoseWithCovarianceStamped_PubSubType>(msg, payload);
  // Header 8 + "map" (4 + 4) = 16: the pose at 16, its y at 24.
  EXPECT_EQ(doubleAt(payload, 24), -7.5);
  EXPECT_EQ(payload.length, 4u + 16u + 56u + 288u);
}

}  // namespace
