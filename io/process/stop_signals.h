// SIGINT and SIGTERM as a stop request that the program polls, so it can end its children and
// its DDS participants cleanly instead of dying mid-write.
#pragma once

#include <atomic>

namespace corca::process {

// While one lives, SIGINT and SIGTERM set its flags instead of ending the process; the previous
// handlers come back when it goes. At most one at a time: a signal handler can only reach a
// global, and these are the process's.
class StopSignals {
 public:
  StopSignals();
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

  // The first signal received (or requested), 0 while none.
  static const std::atomic<int>& signal();
  // True once a stop was received or requested.
  static const std::atomic<bool>& stopped();
  // A stop asked for by the program itself, as if `signal` had arrived; the first one wins.
  static void request(int signal);
};

// While one lives, a reader that goes away (`| head`) does not kill the process: writes to it
// fail instead.
class IgnoredBrokenPipe {
 public:
  IgnoredBrokenPipe();
  ~IgnoredBrokenPipe();
  IgnoredBrokenPipe(const IgnoredBrokenPipe&) = delete;
  IgnoredBrokenPipe& operator=(const IgnoredBrokenPipe&) = delete;
};

}  // namespace corca::process
