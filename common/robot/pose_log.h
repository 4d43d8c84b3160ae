// What a process logs about a robot's pose (issue 21 "Bad input"): the first pose of each kind
// that the filter ignores, and every re-anchoring, as one line naming the robot; later ones only
// as counts in a summary; and each change between seeing and being blind. Pure text: the process
// owns the logger.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "common/robot/pose_filter.h"

namespace corca::robot {

// "not finite", "not newer", "jump", "re-anchored", "accepted".
std::string_view verdictName(PoseVerdict verdict);

// The line to log for `outcome`, or nullopt when it is only counted.
std::optional<std::string> poseWarning(std::string_view robot, const PoseOutcome& outcome);

// "robot R: 120 poses accepted, 3 ignored (1 not finite, 0 not newer, 2 jumps), 0 re-anchored".
std::string poseSummary(std::string_view robot, const PoseFilter& filter);

// Tells when a robot turns blind or sees again, so that each change is logged once.
class BlindWatch {
 public:
  // The line to log when `blind` differs from the last call's (the first call reports a blind
  // robot only: a robot starts seeing).
  std::optional<std::string> update(std::string_view robot, bool blind, double blindAfter);

 private:
  bool blind_ = false;
};

}  // namespace corca::robot
