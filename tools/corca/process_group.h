// The children of `corca launch`: started together, watched together, stopped together. Every
// child's output goes to its own log file; a child dies with the launcher (PDEATHSIG), so even a
// launcher killed with SIGKILL leaves no orphans.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace corca::cli {

struct ChildExit {
  std::size_t index = 0;  // in order of start()
  int exitCode = -1;      // when it exited normally
  int signal = 0;         // the signal that ended it
  long peakRssKb = 0;     // from the kernel's accounting (wait4)
  double cpuSeconds = 0;  // user + system
};

class ProcessGroup {
 public:
  ProcessGroup() = default;
  ProcessGroup(const ProcessGroup&) = delete;
  ProcessGroup& operator=(const ProcessGroup&) = delete;
  ~ProcessGroup();  // kills whatever still runs

  // Starts `argv` with stdout to `outPath` and stderr to `errPath`; returns its index. Throws
  // std::runtime_error when it cannot be started.
  std::size_t start(const std::vector<std::string>& argv, const std::string& outPath,
                    const std::string& errPath);

  // The next child to end, waiting up to `timeout`; nullopt when none ended in that time.
  std::optional<ChildExit> waitAny(std::chrono::milliseconds timeout);
  std::size_t running() const;
  // SIGTERM to every child still running, then SIGKILL to those left after `grace`; collects
  // every exit.
  std::vector<ChildExit> stopAll(std::chrono::milliseconds grace);

 private:
  std::vector<pid_t> pids_;  // -1 once reaped
};

}  // namespace corca::cli
