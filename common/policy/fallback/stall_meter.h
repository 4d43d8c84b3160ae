// The -MAPF trigger's speed test (paper, Experiment: the fallback starts after 250 steps of not
// moving): the mean of an agent's own speed over the last `window` steps.
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

namespace corca {

class StallMeter {
 public:
  explicit StallMeter(int window) : speeds_(static_cast<std::size_t>(window), 0.0) {}

  void add(double speed) {
    sum_ += speed - speeds_[next_];
    speeds_[next_] = speed;
    next_ = (next_ + 1) % speeds_.size();
    if (count_ < speeds_.size()) ++count_;
  }
  // Forget the history: a fresh window must fill before the agent counts as stalled again, so a
  // dissolved group cannot re-trigger on speeds recorded before or during its fallback.
  void reset() {
    std::fill(speeds_.begin(), speeds_.end(), 0.0);
    sum_ = 0.0;
    next_ = 0;
    count_ = 0;
  }
  // A full window whose mean speed is below `threshold`.
  bool stalled(double threshold) const {
    return count_ == speeds_.size() && sum_ < threshold * static_cast<double>(speeds_.size());
  }

 private:
  std::vector<double> speeds_;
  double sum_ = 0.0;
  std::size_t next_ = 0;
  std::size_t count_ = 0;
};

}  // namespace corca
