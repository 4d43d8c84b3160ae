// The sweep's progress on stderr: a bar redrawn in place on a terminal, otherwise a plain line
// every kPlainProgressEvery runs, and a summary at the end.
#pragma once

#include <cstddef>
#include <string>

#include "tools/corca/sweep/child_result.h"

namespace corca::cli {

inline constexpr int kPlainProgressEvery = 10;

// "42s", "3m07s", "2h05m".
std::string formatDuration(double seconds);

// The counts, and the text made from them.
class ProgressTally {
 public:
  ProgressTally(std::size_t total, int jobs) : total_(total), jobs_(jobs) {}

  // `solved`: the run ended with every agent at its goal (an ok run may still be unsolved).
  void record(Outcome outcome, bool solved, double seconds);
  std::size_t done() const { return done_; }
  std::size_t total() const { return total_; }
  // "120/350 runs, 0 failed, 41 unsolved, ETA 1m06s", after a 30-wide bar when `bar`.
  std::string line(bool bar) const;
  std::string summary(std::size_t skipped) const;

 private:
  std::size_t total_;
  int jobs_;
  std::size_t done_ = 0, ok_ = 0, timeouts_ = 0, crashes_ = 0, errors_ = 0, unsolved_ = 0;
  double seconds_ = 0.0;
};

// Prints a ProgressTally to stderr as it changes.
class Progress {
 public:
  Progress(std::size_t total, int jobs);
  void record(Outcome outcome, bool solved, double seconds);
  void finish(std::size_t skipped);

 private:
  ProgressTally tally_;
  bool tty_;
};

}  // namespace corca::cli
