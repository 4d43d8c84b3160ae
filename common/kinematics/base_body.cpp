#include "common/kinematics/base_body.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace corca {
namespace {

bool sameCommand(const BaseCommand& a, const BaseCommand& b) {
  return a.vx == b.vx && a.vy == b.vy && a.omega == b.omega;
}

}  // namespace

BaseBody::BaseBody(BaseKind kind, const BaseLimits& limits, double delay, const Pose2& start,
                   double time, const BaseCommand& velocity)
    : kind_(kind),
      limits_(limits),
      delay_(delay),
      pose_(start),
      time_(time),
      lastCommandTime_(time) {
  if (auto bad = checkBaseLimits(limits)) throw std::invalid_argument("base limits: " + *bad);
  if (!std::isfinite(delay) || delay < 0.0)
    throw std::invalid_argument("actuation delay: must be at least 0 s");
  velocity_ = target_ = clampToSpeeds(kind, limits, velocity);
}

void BaseBody::command(double time, const BaseCommand& cmd) {
  if (!(time >= lastCommandTime_))
    throw std::invalid_argument("base command at " + std::to_string(time) +
                                " s comes before the previous one at " +
                                std::to_string(lastCommandTime_) + " s");
  lastCommandTime_ = time;
  const BaseCommand limited = clampToSpeeds(kind_, limits_, cmd);
  if (!sameCommand(limited, cmd)) ++clamped_;
  pending_.push_back(Pending{time + delay_, limited});
}

void BaseBody::advanceTo(double time, double step) {
  if (!(step > 0.0)) throw std::invalid_argument("integration step: must be positive");
  if (!(time >= time_))
    throw std::invalid_argument("cannot integrate back from " + std::to_string(time_) + " s to " +
                                std::to_string(time) + " s");
  while (true) {
    while (!pending_.empty() && pending_.front().effective <= time_) {
      target_ = pending_.front().command;
      pending_.pop_front();
    }
    if (time_ >= time) break;
    double until = std::min(time, time_ + step);
    if (!pending_.empty()) until = std::min(until, pending_.front().effective);
    integrate(until - time_);
    time_ = until;
  }
}

void BaseBody::integrate(double span) {
  const BaseCommand before = velocity_;
  const double linearStep = limits_.maxAccel * span;
  if (kind_ == BaseKind::kHolonomic) {
    const Vec2 now(velocity_.vx, velocity_.vy);
    Vec2 change = Vec2(target_.vx, target_.vy) - now;
    if (change.norm() > linearStep) change *= linearStep / change.norm();
    velocity_.vx = now.x() + change.x();
    velocity_.vy = now.y() + change.y();
  } else {
    velocity_.vx = stepTowards(velocity_.vx, target_.vx, linearStep);
    velocity_.vy = 0.0;
  }
  velocity_.omega = stepTowards(velocity_.omega, target_.omega, limits_.maxAngularAccel * span);
  // The velocity ramps linearly over the step: move at its mean along the arc that the mean
  // turn rate bends it on (the chord of an arc of angle 2x is sin(x) / x of its length, along
  // the mid heading), exact while the velocity holds.
  BaseCommand mean;
  mean.vx = 0.5 * (before.vx + velocity_.vx);
  mean.vy = 0.5 * (before.vy + velocity_.vy);
  mean.omega = 0.5 * (before.omega + velocity_.omega);
  const double half = 0.5 * mean.omega * span;
  const double chord = std::abs(half) < 1e-6 ? 1.0 - half * half / 6.0 : std::sin(half) / half;
  pose_.position += chord * span * corca::worldVelocity(mean, pose_.heading + half);
  pose_.heading = wrapAngle(pose_.heading + mean.omega * span);
}

}  // namespace corca
