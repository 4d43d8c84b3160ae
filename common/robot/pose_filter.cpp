#include "common/robot/pose_filter.h"

#include <cmath>

namespace corca::robot {
namespace {

bool finite(const StampedPose& s) {
  return std::isfinite(s.pose.x) && std::isfinite(s.pose.y) && std::isfinite(s.pose.yaw) &&
         std::isfinite(s.stamp) && std::isfinite(s.received);
}

}  // namespace

PoseFilter::PoseFilter(const PoseFilterParams& params) : params_(params) {}

bool PoseFilter::consistent(const StampedPose& from, const StampedPose& to) const {
  const double age = to.stamp - from.stamp;
  const double moved = std::hypot(to.pose.x - from.pose.x, to.pose.y - from.pose.y);
  return age > 0.0 && moved <= params_.max_speed * age + params_.slack;
}

PoseOutcome PoseFilter::ignored(PoseVerdict verdict) {
  const std::int64_t n = ++counts_[static_cast<int>(verdict)];
  return {verdict, n == 1, n};
}

PoseOutcome PoseFilter::offer(const StampedPose& sample) {
  if (!finite(sample)) return ignored(PoseVerdict::kNotFinite);
  if (!anchor_) {
    anchor_ = sample;
    ++counts_[static_cast<int>(PoseVerdict::kAccepted)];
    return {PoseVerdict::kAccepted, false, counts_[static_cast<int>(PoseVerdict::kAccepted)]};
  }
  if (sample.stamp <= anchor_->stamp) return ignored(PoseVerdict::kNotNewer);
  if (consistent(*anchor_, sample)) {
    anchor_ = sample;
    chainLast_.reset();
    chain_ = 0;
    const std::int64_t n = ++counts_[static_cast<int>(PoseVerdict::kAccepted)];
    return {PoseVerdict::kAccepted, false, n};
  }
  // After a jump, the run of poses that may re-anchor is judged against its own newest pose, so
  // that a reset odometry is recognised however far it is from the old anchor.
  if (chainLast_ && consistent(*chainLast_, sample)) {
    ++chain_;
  } else {
    chain_ = 1;
  }
  chainLast_ = sample;
  if (chain_ >= params_.reanchor_count) {
    anchor_ = sample;
    chainLast_.reset();
    chain_ = 0;
    const std::int64_t n = ++counts_[static_cast<int>(PoseVerdict::kReanchored)];
    return {PoseVerdict::kReanchored, n == 1, n};
  }
  return ignored(PoseVerdict::kJump);
}

bool PoseFilter::blind(double now) const {
  return !anchor_ || !(now - anchor_->received <= params_.blind_after);
}

std::int64_t PoseFilter::count(PoseVerdict verdict) const {
  return counts_[static_cast<int>(verdict)];
}

}  // namespace corca::robot
