// The wall-clock agent loop's schedule (issue 21, item 1; docs/realtime.md): cycle k starts at
// start + k * period on the process's steady clock, so a late cycle never shifts the ones after
// it (no drift), and a cycle whose start has passed while an earlier one was still running is
// skipped rather than run late. Pure: fed with times as numbers (seconds on any clock).
#pragma once

#include <cstdint>

#include "common/realtime/loop_stats.h"

namespace corca {

class CycleSchedule {
 public:
  CycleSchedule(double start, double period);

  double period() const { return period_; }
  double startOf(std::int64_t cycle) const;
  // The cycle to run next, at time `now`, after cycle `last` ran (-1: none yet): the newest
  // whose start has passed, or last + 1 when that one has not started yet. Cycles between
  // last + 1 and the answer are skipped.
  std::int64_t next(std::int64_t last, double now) const;

 private:
  double start_;
  double period_;
};

// Carries the loop's timing into its statistics: when each cycle started and published.
class LoopTimer {
 public:
  explicit LoopTimer(const CycleSchedule& schedule) : schedule_(schedule) {}

  // Cycle `cycle` began at `now` (after the wait for its start); cycles skipped since the
  // previous one count as missed deadlines.
  void started(std::int64_t cycle, double now);
  // It published at `now`: past the next cycle's start, that is a deadline miss.
  void published(std::int64_t cycle, double now);

  const LoopStats& stats() const { return stats_; }

 private:
  const CycleSchedule& schedule_;
  LoopStats stats_;
  std::int64_t last_ = -1;
};

}  // namespace corca
