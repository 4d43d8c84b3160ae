// What a real-time loop reports (issue 21, targets): cycles, deadline misses, and the spread of
// cycle start times and state ages as histograms that add up across processes, so a fleet's
// percentiles come from every robot's counts rather than from an average of percentiles.
#pragma once

#include <array>
#include <cstdint>

namespace corca {

// Durations in 512 bins of `binSeconds` (0.1 ms: up to 51.2 ms), everything longer in the last.
class DurationHistogram {
 public:
  static constexpr int kBins = 512;
  explicit DurationHistogram(double binSeconds = 1e-4) : binSeconds_(binSeconds) {}
  double binSeconds() const { return binSeconds_; }

  void add(double seconds);
  void merge(const DurationHistogram& other);
  std::uint64_t count() const { return total_; }
  // The smallest duration that `fraction` of the samples do not exceed (the upper edge of its
  // bin); 0 when empty. The overflow bin answers its lower edge: "at least".
  double quantile(double fraction) const;

  const std::array<std::uint32_t, kBins>& bins() const { return bins_; }
  // From counts sent by another process (bins beyond kBins are added to the last).
  void addCounts(const std::uint32_t* counts, std::size_t n);

 private:
  double binSeconds_;
  std::array<std::uint32_t, kBins> bins_{};
  std::uint64_t total_ = 0;
};

struct LoopStats {
  static constexpr double kStateAgeBinSeconds = 1e-3;
  std::int64_t cycles = 0;          // cycles run
  std::int64_t deadlineMisses = 0;  // published after the next cycle's start, or skipped
  std::int64_t skipped = 0;         // never run: their start passed during an earlier one
  DurationHistogram startLag;       // cycle start - scheduled start (wall s)
  DurationHistogram stateAge{kStateAgeBinSeconds};  // age of the neighbour states decisions
                                                    // used (run s: up to 512 ms in 1 ms bins)

  void merge(const LoopStats& other);
};

}  // namespace corca
