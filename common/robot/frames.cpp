#include "common/robot/frames.h"

#include <charconv>
#include <cmath>
#include <limits>
#include <numbers>

namespace corca::robot {

double wrapAngle(double angle) {
  double wrapped = std::remainder(angle, 2.0 * std::numbers::pi);
  if (wrapped <= -std::numbers::pi) wrapped += 2.0 * std::numbers::pi;
  return wrapped;
}

Quaternion quaternionOfYaw(double yaw) {
  return {0.0, 0.0, std::sin(yaw / 2.0), std::cos(yaw / 2.0)};
}

double yawOfQuaternion(const Quaternion& q) {
  const double norm = q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w;
  if (!(norm > 0.0)) return std::numeric_limits<double>::quiet_NaN();
  // The x axis rotated by q, divided by |q|^2, so that unnormalised quaternions give the same yaw.
  const double ax = q.w * q.w + q.x * q.x - q.y * q.y - q.z * q.z;
  const double ay = 2.0 * (q.x * q.y + q.w * q.z);
  return std::atan2(ay, ax);
}

Pose2 FrameMap::toMap(const Pose2& p) const {
  const double c = std::cos(origin.yaw);
  const double s = std::sin(origin.yaw);
  return {origin.x + c * p.x - s * p.y, origin.y + s * p.x + c * p.y,
          wrapAngle(origin.yaw + p.yaw)};
}

Pose2 FrameMap::toOdom(const Pose2& p) const {
  const double c = std::cos(origin.yaw);
  const double s = std::sin(origin.yaw);
  const double dx = p.x - origin.x;
  const double dy = p.y - origin.y;
  return {c * dx + s * dy, -s * dx + c * dy, wrapAngle(p.yaw - origin.yaw)};
}

PlanarVelocity mapToBase(const PlanarVelocity& v, double yaw) {
  const double c = std::cos(yaw);
  const double s = std::sin(yaw);
  return {c * v.x + s * v.y, -s * v.x + c * v.y};
}

PlanarVelocity baseToMap(const PlanarVelocity& v, double yaw) {
  const double c = std::cos(yaw);
  const double s = std::sin(yaw);
  return {c * v.x - s * v.y, s * v.x + c * v.y};
}

}  // namespace corca::robot

namespace corca::robot {

std::optional<FrameMap> parseFrameMap(std::string_view text, std::string& error) {
  double values[3] = {0.0, 0.0, 0.0};
  std::string_view rest = text;
  for (int i = 0; i < 3; ++i) {
    const std::size_t comma = rest.find(',');
    const std::string_view field = rest.substr(0, comma);
    if ((comma == std::string_view::npos) != (i == 2)) {
      error =
          std::string("odometry origin '").append(text).append("' is not x,y,yaw (three numbers)");
      return std::nullopt;
    }
    const char* end = field.data() + field.size();
    const auto [ptr, ec] = std::from_chars(field.data(), end, values[i]);
    if (field.empty() || ec != std::errc() || ptr != end || !std::isfinite(values[i])) {
      error = std::string("odometry origin '")
                  .append(text)
                  .append("': '")
                  .append(field)
                  .append("' is not a finite number");
      return std::nullopt;
    }
    if (comma != std::string_view::npos) rest = rest.substr(comma + 1);
  }
  return FrameMap{{values[0], values[1], values[2]}};
}

}  // namespace corca::robot
