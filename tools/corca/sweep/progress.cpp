#include "tools/corca/sweep/progress.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace corca::cli {

std::string formatDuration(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  char buffer[32];
  if (s >= 3600) {
    std::snprintf(buffer, sizeof buffer, "%ldh%02ldm", s / 3600, s / 60 % 60);
  } else if (s >= 60) {
    std::snprintf(buffer, sizeof buffer, "%ldm%02lds", s / 60, s % 60);
  } else {
    std::snprintf(buffer, sizeof buffer, "%lds", s);
  }
  return buffer;
}

void ProgressTally::record(Outcome outcome, bool solved, double seconds) {
  ++done_;
  seconds_ += seconds;
  if (outcome == Outcome::kOk && !solved) ++unsolved_;
  switch (outcome) {
    case Outcome::kOk:
      ++ok_;
      break;
    case Outcome::kTimeout:
      ++timeouts_;
      break;
    case Outcome::kCrash:
      ++crashes_;
      break;
    case Outcome::kError:
      ++errors_;
      break;
  }
}

std::string ProgressTally::line(bool bar) const {
  // Appended piece by piece: GCC 12 sees a false overlap (-Wrestrict) in a chain of operator+.
  std::string s;
  if (bar) {
    constexpr std::size_t kWidth = 30;
    const std::size_t filled = total_ == 0 ? kWidth : done_ * kWidth / total_;
    s.append("[").append(filled, '#').append(kWidth - filled, '.').append("] ");
  }
  s.append(std::to_string(done_)).append("/").append(std::to_string(total_)).append(" runs, ");
  s.append(std::to_string(done_ - ok_)).append(" failed, ");
  s.append(std::to_string(unsolved_)).append(" unsolved");
  const std::size_t left = total_ - done_;
  if (left > 0 && done_ > 0) {
    // Runs go jobs at a time, so the remaining ones take their mean duration per batch.
    const double parallel =
        static_cast<double>(std::min<std::size_t>(left, static_cast<std::size_t>(jobs_)));
    s.append(", ETA ").append(formatDuration(seconds_ / static_cast<double>(done_) *
                                             static_cast<double>(left) / parallel));
  }
  return s;
}

std::string ProgressTally::summary(std::size_t skipped) const {
  char buffer[256];
  std::snprintf(buffer, sizeof buffer,
                "done %zu, skipped %zu (already present), ok %zu (of which unsolved %zu), "
                "timeouts %zu, crashes %zu, errors %zu",
                done_, skipped, ok_, unsolved_, timeouts_, crashes_, errors_);
  return buffer;
}

Progress::Progress(std::size_t total, int jobs) : tally_(total, jobs), tty_(::isatty(2) == 1) {}

void Progress::record(Outcome outcome, bool solved, double seconds) {
  tally_.record(outcome, solved, seconds);
  if (tty_) {
    std::fprintf(stderr, "\r%s\x1b[K", tally_.line(true).c_str());
  } else if (tally_.done() % kPlainProgressEvery == 0 || tally_.done() == tally_.total()) {
    std::fprintf(stderr, "corca sweep: %s\n", tally_.line(false).c_str());
  }
  std::fflush(stderr);
}

void Progress::finish(std::size_t skipped) {
  if (tty_ && tally_.done() > 0) std::fputc('\n', stderr);
  std::fprintf(stderr, "corca sweep: %s\n", tally_.summary(skipped).c_str());
}

}  // namespace corca::cli
