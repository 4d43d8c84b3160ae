// The noise on the poses the real-time world publishes (issue 21, item 4): Gaussian, added to
// each published pose and never to the true state, so it does not accumulate. Every draw is
// keyed by (seed, robot, sample), never by the order of the questions, so the same seed gives
// the same noise whichever robot is asked first.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "common/kinematics/base_model.h"

namespace corca {

struct PoseNoise {
  double positionSigma = 0.01;  // m, on each axis
  double headingSigma = 0.01;   // rad
  std::uint64_t seed = 1;
};

// The first sigma that is negative or not finite, as "field: reason", or nullopt.
std::optional<std::string> checkPoseNoise(const PoseNoise& noise);

// `truth` as published for `robot`'s `sample`-th pose (the caller numbers them, e.g. by the
// world's integration step): each coordinate plus its own normal draw, the heading wrapped.
Pose2 publishedPose(const PoseNoise& noise, std::uint32_t robot, std::uint64_t sample,
                    const Pose2& truth);

}  // namespace corca
