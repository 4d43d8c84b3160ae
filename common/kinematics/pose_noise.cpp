#include "common/kinematics/pose_noise.h"

#include <cmath>
#include <numbers>

#include "common/random/splitmix64.h"

namespace corca {
namespace {

std::uint64_t mixIn(std::uint64_t key, std::uint64_t part) {
  return SplitMix64(key ^ part).next();
}

// Uniform in (0, 1]: never 0, so its logarithm is finite.
double unitOpen(std::uint64_t bits) {
  return (static_cast<double>(bits >> 11) + 1.0) * 0x1.0p-53;
}

// Two independent standard normal draws (Box-Muller) from one key.
std::pair<double, double> normalPair(std::uint64_t key) {
  SplitMix64 draws(key);
  const double radius = std::sqrt(-2.0 * std::log(unitOpen(draws.next())));
  const double angle = 2.0 * std::numbers::pi * unitOpen(draws.next());
  return {radius * std::cos(angle), radius * std::sin(angle)};
}

}  // namespace

std::optional<std::string> checkPoseNoise(const PoseNoise& noise) {
  if (!std::isfinite(noise.positionSigma) || noise.positionSigma < 0.0)
    return std::string("pose_noise_position: must be at least 0 m");
  if (!std::isfinite(noise.headingSigma) || noise.headingSigma < 0.0)
    return std::string("pose_noise_heading: must be at least 0 rad");
  return std::nullopt;
}

Pose2 publishedPose(const PoseNoise& noise, std::uint32_t robot, std::uint64_t sample,
                    const Pose2& truth) {
  const std::uint64_t key = mixIn(mixIn(noise.seed, robot), sample);
  const auto [dx, dy] = normalPair(mixIn(key, 1));
  const double dh = normalPair(mixIn(key, 2)).first;
  Pose2 out = truth;
  out.position += noise.positionSigma * Vec2(dx, dy);
  out.heading = wrapAngle(truth.heading + noise.headingSigma * dh);
  return out;
}

}  // namespace corca
