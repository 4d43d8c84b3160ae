// Frames of a robot's pose (issue 21 item 2, docs/robot-interface.md "Frames"): a planar pose and
// its yaw as ROS 2 carries it (a unit quaternion about z), and the rigid map from a robot's
// odometry frame onto the map frame the agents plan in.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace corca::robot {

// A pose in the plane: position in metres, yaw in radians (counter-clockwise from +x).
struct Pose2 {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;
};

struct Quaternion {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
  double w = 1.0;
};

// The angle in (-pi, pi].
double wrapAngle(double angle);

// The rotation about z by `yaw`.
Quaternion quaternionOfYaw(double yaw);
// The heading of a rotation: the yaw of its x axis projected onto the plane. Any non-zero
// quaternion works (it need not be normalised); the zero quaternion gives NaN, so that the
// pose filter rejects it like any other non-finite pose.
double yawOfQuaternion(const Quaternion& q);

// Where the odometry frame's origin lies in the map frame: a pose (x, y, yaw) read in odom is
// at origin ∘ pose in the map.
struct FrameMap {
  Pose2 origin;

  Pose2 toMap(const Pose2& inOdom) const;
  Pose2 toOdom(const Pose2& inMap) const;
};

// A velocity given in the map frame, expressed in the frame of a base heading `yaw` (what a
// base's command takes), and back.
struct PlanarVelocity {
  double x = 0.0;
  double y = 0.0;
};
PlanarVelocity mapToBase(const PlanarVelocity& inMap, double yaw);
PlanarVelocity baseToMap(const PlanarVelocity& inBase, double yaw);

}  // namespace corca::robot

namespace corca::robot {

// "x,y,yaw" (metres, metres, radians) as the odometry origin in the map, e.g. "2.5,-1,1.5708".
// On a malformed text, nullopt and `error` says what is wrong in one line.
std::optional<FrameMap> parseFrameMap(std::string_view text, std::string& error);

}  // namespace corca::robot
