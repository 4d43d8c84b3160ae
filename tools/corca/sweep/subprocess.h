// Runs one child process to completion under a wall-clock limit, capturing what it prints.
// The child gets its own process group so a timeout or a cancelled sweep can kill everything it
// started, and it dies with the thread that started it, so a killed sweep leaves no orphans.
#pragma once

#include <atomic>
#include <chrono>
#include <cstddef>
#include <string>
#include <vector>

namespace corca::cli {

struct SubprocessOptions {
  std::string program;  // what to execute; empty: argv[0]
  std::chrono::duration<double> timeLimit{600.0};
  // Polled while the child runs; once nonzero, that signal is forwarded to the child's group,
  // which gets SIGKILL after cancelGrace if it is still there.
  const std::atomic<int>* cancelSignal = nullptr;
  std::chrono::duration<double> cancelGrace{1.0};
  // stderr can be arbitrarily chatty; only its tail is kept.
  std::size_t stderrKeep = 64 * 1024;
};

struct SubprocessResult {
  bool started = false;  // false: fork or exec failed, see spawnError
  std::string spawnError;
  std::string out;
  std::string err;  // the last stderrKeep bytes
  bool timedOut = false;
  bool cancelled = false;
  int exitCode = -1;  // when it exited normally, else -1
  int signal = 0;     // the signal that ended it, else 0
  double seconds = 0.0;
};

// No PATH search. Never throws for a failing child.
SubprocessResult runSubprocess(const std::vector<std::string>& argv,
                               const SubprocessOptions& options);

}  // namespace corca::cli
