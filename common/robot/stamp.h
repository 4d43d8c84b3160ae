// builtin_interfaces/Time as seconds and back (issue 21 item 2): ROS 2 stamps are whole seconds
// plus nanoseconds within the second, so a time before 1970 has a negative `sec` and a positive
// `nanosec`.
#pragma once

#include <cstdint>

namespace corca::robot {

struct RosTime {
  std::int32_t sec = 0;
  std::uint32_t nanosec = 0;
};

// Rounded to the nearest nanosecond; NaN, infinities and times beyond what sec holds clamp to
// the range's ends (a command's stamp is informative, never refused).
RosTime rosTimeOf(double seconds);
// NaN when nanosec is 1e9 or more: such a stamp is malformed, and a pose carrying it is rejected
// as non-finite.
double secondsOf(const RosTime& time);

}  // namespace corca::robot
