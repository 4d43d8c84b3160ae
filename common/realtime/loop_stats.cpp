#include "common/realtime/loop_stats.h"

#include <algorithm>
#include <cmath>

namespace corca {

void DurationHistogram::add(double seconds) {
  const double bin = std::floor(std::max(seconds, 0.0) / binSeconds_);
  const auto at = bin >= kBins - 1 ? kBins - 1 : static_cast<int>(bin);
  ++bins_[static_cast<std::size_t>(at)];
  ++total_;
}

void DurationHistogram::merge(const DurationHistogram& other) {
  addCounts(other.bins_.data(), other.bins_.size());
}

void DurationHistogram::addCounts(const std::uint32_t* counts, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    bins_[std::min(i, bins_.size() - 1)] += counts[i];
    total_ += counts[i];
  }
}

double DurationHistogram::quantile(double fraction) const {
  if (total_ == 0) return 0.0;
  const auto wanted =
      static_cast<std::uint64_t>(std::ceil(std::clamp(fraction, 0.0, 1.0) * double(total_)));
  std::uint64_t seen = 0;
  for (int i = 0; i < kBins; ++i) {
    seen += bins_[static_cast<std::size_t>(i)];
    if (seen >= std::max<std::uint64_t>(wanted, 1))
      return (i == kBins - 1 ? i : i + 1) * binSeconds_;
  }
  return (kBins - 1) * binSeconds_;
}

void LoopStats::merge(const LoopStats& other) {
  cycles += other.cycles;
  deadlineMisses += other.deadlineMisses;
  skipped += other.skipped;
  startLag.merge(other.startLag);
  stateAge.merge(other.stateAge);
}

}  // namespace corca
