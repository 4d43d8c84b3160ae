#include "common/robot/stamp.h"

#include <cmath>
#include <limits>

namespace corca::robot {
namespace {

constexpr std::int64_t kNanosPerSecond = 1'000'000'000;

}  // namespace

RosTime rosTimeOf(double seconds) {
  constexpr double kMin = std::numeric_limits<std::int32_t>::min();
  constexpr double kMax = std::numeric_limits<std::int32_t>::max();
  if (std::isnan(seconds) || seconds < kMin) return {std::numeric_limits<std::int32_t>::min(), 0};
  if (seconds >= kMax + 1.0) return {std::numeric_limits<std::int32_t>::max(), 999'999'999};
  double whole = std::floor(seconds);
  auto nanos = static_cast<std::int64_t>(std::llround((seconds - whole) * 1e9));
  if (nanos >= kNanosPerSecond) {  // rounding carried into the next second
    nanos -= kNanosPerSecond;
    whole += 1.0;
  }
  if (whole > kMax) return {std::numeric_limits<std::int32_t>::max(), 999'999'999};
  return {static_cast<std::int32_t>(whole), static_cast<std::uint32_t>(nanos)};
}

double secondsOf(const RosTime& time) {
  if (time.nanosec >= kNanosPerSecond) return std::numeric_limits<double>::quiet_NaN();
  return static_cast<double>(time.sec) + static_cast<double>(time.nanosec) * 1e-9;
}

}  // namespace corca::robot
