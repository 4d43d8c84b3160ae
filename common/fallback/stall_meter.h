// The -MAPF trigger's stall test (paper, Experiment: the fallback starts after 250 steps of not
// moving): the mean of an agent's own speed over the last `window` steps. It also counts an
// agent that keeps moving without getting any nearer its goal for `noProgressWindow` steps: two
// agents face to face in a one-cell aisle push each other back and forth as a pair, at well
// above the speed threshold, for ever.
#pragma once

#include <algorithm>
#include <cstddef>
#include <limits>
#include <vector>

namespace corca {

class StallMeter {
 public:
  // noProgressWindow 0: only the speed test.
  explicit StallMeter(int window, int noProgressWindow = 0)
      : speeds_(static_cast<std::size_t>(window), 0.0), noProgressWindow_(noProgressWindow) {}

  void add(double speed) {
    sum_ += speed - speeds_[next_];
    speeds_[next_] = speed;
    next_ = (next_ + 1) % speeds_.size();
    if (count_ < speeds_.size()) ++count_;
  }
  // The agent's distance to its goal this step: progress is a new best by at least kStep.
  void addDistance(double distanceToGoal) {
    if (distanceToGoal < best_ - kStep) {
      best_ = distanceToGoal;
      sinceProgress_ = 0;
    } else {
      ++sinceProgress_;
    }
  }
  // Waiting on purpose (for a corridor) is not a lack of progress: start the count afresh.
  void restartProgress() {
    best_ = std::numeric_limits<double>::infinity();
    sinceProgress_ = 0;
  }
  // Forget the history: a fresh window must fill before the agent counts as stalled again, so a
  // dissolved group cannot re-trigger on speeds recorded before or during its fallback.
  void reset() {
    resetSpeeds();
    restartProgress();
  }
  // Forget the speeds only: the count of steps without progress goes on.
  void resetSpeeds() {
    std::fill(speeds_.begin(), speeds_.end(), 0.0);
    sum_ = 0.0;
    next_ = 0;
    count_ = 0;
  }
  // A full window whose mean speed is below `threshold`, or no progress for noProgressWindow.
  bool stalled(double threshold) const {
    const bool slow =
        count_ == speeds_.size() && sum_ < threshold * static_cast<double>(speeds_.size());
    return slow || (noProgressWindow_ > 0 && sinceProgress_ >= noProgressWindow_);
  }

 private:
  // Metres nearer the goal that count as progress: half a cell, more than the to and fro of a
  // pushed pair, which must not count.
  static constexpr double kStep = 0.5;

  std::vector<double> speeds_;
  double sum_ = 0.0;
  std::size_t next_ = 0;
  std::size_t count_ = 0;
  int noProgressWindow_ = 0;
  double best_ = std::numeric_limits<double>::infinity();
  int sinceProgress_ = 0;
};

}  // namespace corca
