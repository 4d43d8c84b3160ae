#include "common/realtime/cycle_schedule.h"

#include <cmath>

namespace corca {

CycleSchedule::CycleSchedule(double start, double period) : start_(start), period_(period) {}

double CycleSchedule::startOf(std::int64_t cycle) const {
  return start_ + static_cast<double>(cycle) * period_;
}

std::int64_t CycleSchedule::next(std::int64_t last, double now) const {
  const double since = (now - start_) / period_;
  const auto due = static_cast<std::int64_t>(std::floor(since));
  return due > last ? due : last + 1;
}

void LoopTimer::started(std::int64_t cycle, double now) {
  if (last_ >= 0 && cycle > last_ + 1) {
    stats_.skipped += cycle - last_ - 1;
    stats_.deadlineMisses += cycle - last_ - 1;
  }
  last_ = cycle;
  ++stats_.cycles;
  const double lag = now - schedule_.startOf(cycle);
  stats_.startLag.add(lag > 0.0 ? lag : 0.0);
}

void LoopTimer::published(std::int64_t cycle, double now) {
  if (now > schedule_.startOf(cycle + 1)) ++stats_.deadlineMisses;
}

}  // namespace corca
