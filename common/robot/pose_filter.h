// Pose hygiene for a robot's own pose (issue 21 item 2 and "Bad input"; docs/robot-interface.md
// "Pose rules"). The filter is fed each pose the robot reports, in the map frame, with its stamp
// (the robot's time) and the time it was received (the agent's), both in seconds:
//   - a pose with a NaN or infinite value (or stamp) is ignored and counted;
//   - a pose no newer than the last one accepted is ignored and counted (a late duplicate);
//   - a pose further from the last accepted one than max_speed x (stamp difference) + slack is
//     a jump: ignored and counted, unless it starts a run of `reanchor_count` poses consistent
//     with each other (the same speed rule between consecutive ones), which re-anchors the
//     filter on the last of them (an odometry reset, or a localiser that corrected itself);
//   - no pose accepted for `blind_after` seconds of receive time (or none yet) makes the robot
//     blind: its agent commands zero and says so.
// It returns what happened; the process logs (the first warning of each kind naming the robot,
// then counts).
#pragma once

#include <cstdint>
#include <optional>

#include "common/robot/frames.h"

namespace corca::robot {

struct PoseFilterParams {
  double max_speed = 1.0;    // m/s: the fastest the base can move (its own limit, not the plan's)
  double slack = 0.05;       // m: noise a pose may add on top of the motion its age allows
  double blind_after = 0.5;  // s of receive time without an accepted pose
  int reanchor_count = 10;   // consistent poses after a jump that re-anchor the filter
};

struct StampedPose {
  Pose2 pose;             // map frame
  double stamp = 0.0;     // s, the robot's clock
  double received = 0.0;  // s, the agent's clock
};

enum class PoseVerdict {
  kAccepted,
  kReanchored,  // accepted: the last of `reanchor_count` consistent poses after a jump
  kNotFinite,   // ignored
  kNotNewer,    // ignored: stamp not after the last accepted one
  kJump,        // ignored: too far from the last accepted pose for its age
};

struct PoseOutcome {
  PoseVerdict verdict = PoseVerdict::kAccepted;
  // For an ignored pose: true the first time this kind of fault is seen (log it naming the
  // robot), and how many of this kind so far (report later ones as a count).
  bool first = false;
  std::int64_t count = 0;
};

class PoseFilter {
 public:
  explicit PoseFilter(const PoseFilterParams& params = {});

  PoseOutcome offer(const StampedPose& sample);

  // The last accepted pose, or nullopt before the first.
  const std::optional<StampedPose>& pose() const { return anchor_; }
  // True when no pose was accepted within blind_after of `now` (receive clock), or none ever.
  bool blind(double now) const;

  std::int64_t count(PoseVerdict verdict) const;
  // Poses waiting, consistent with each other, to re-anchor the filter after a jump.
  int pendingReanchor() const { return chain_; }

 private:
  bool consistent(const StampedPose& from, const StampedPose& to) const;
  PoseOutcome ignored(PoseVerdict verdict);

  PoseFilterParams params_;
  std::optional<StampedPose> anchor_;
  std::optional<StampedPose> chainLast_;  // the newest pose of the current run after a jump
  int chain_ = 0;
  std::int64_t counts_[5] = {0, 0, 0, 0, 0};
};

}  // namespace corca::robot
