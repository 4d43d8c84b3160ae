// A robot's true base in the real-time world (issue 21, item 4): commands act after an actuation
// delay, velocities change at most at the acceleration limits, and the pose is integrated in
// steps the world chooses (100 Hz or more). Fed with values: times are seconds on the world's
// clock, given by the caller. Noise belongs to what the world publishes (pose_noise.h), never
// to this true state.
#pragma once

#include <cstdint>
#include <deque>

#include "common/kinematics/base_model.h"

namespace corca {

class BaseBody {
 public:
  // At `start` at time `time`, moving at `velocity` (cut to the speed limits), which it holds
  // until commanded otherwise. `delay` >= 0 s; throws std::invalid_argument on limits that
  // checkBaseLimits() refuses or a negative or non-finite delay.
  BaseBody(BaseKind kind, const BaseLimits& limits, double delay, const Pose2& start,
           double time = 0.0, const BaseCommand& velocity = {});

  // A command given at `time` acts from time + delay on: the base's velocity ramps towards it
  // at the acceleration limits. Commands are cut to the speed limits (clampToSpeeds: vy of a
  // differential base dropped, a command that is not finite becomes a stop), counted in
  // clampedCommands(). Throws std::invalid_argument when `time` is before the previous
  // command's.
  void command(double time, const BaseCommand& cmd);

  // Integrates up to `time` in steps of at most `step` s, ending a step wherever a command
  // takes effect. Throws std::invalid_argument when `time` is before time() or `step` is not
  // positive.
  void advanceTo(double time, double step);

  double time() const { return time_; }
  const Pose2& pose() const { return pose_; }
  // The velocity the base moves at now, in its own frame.
  const BaseCommand& velocity() const { return velocity_; }
  Vec2 worldVelocity() const { return corca::worldVelocity(velocity_, pose_.heading); }
  // The command the base is ramping towards now (the last one in effect).
  const BaseCommand& target() const { return target_; }
  std::int64_t clampedCommands() const { return clamped_; }

 private:
  void integrate(double span);

  BaseKind kind_;
  BaseLimits limits_;
  double delay_;
  Pose2 pose_;
  double time_;
  BaseCommand velocity_;
  BaseCommand target_;
  struct Pending {
    double effective = 0.0;
    BaseCommand command;
  };
  std::deque<Pending> pending_;
  double lastCommandTime_;
  std::int64_t clamped_ = 0;
};

}  // namespace corca
