#include "tools/corca/process_group.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <thread>

namespace corca::cli {
namespace {

ChildExit exitOf(std::size_t index, int status, const rusage& usage) {
  ChildExit e;
  e.index = index;
  if (WIFEXITED(status)) e.exitCode = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) e.signal = WTERMSIG(status);
  e.peakRssKb = usage.ru_maxrss;
  const auto seconds = [](const timeval& t) {
    return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec);
  };
  e.cpuSeconds = seconds(usage.ru_utime) + seconds(usage.ru_stime);
  return e;
}

}  // namespace

ProcessGroup::~ProcessGroup() {
  for (pid_t pid : pids_)
    if (pid > 0) ::kill(pid, SIGKILL);
  for (pid_t pid : pids_)
    if (pid > 0) ::waitpid(pid, nullptr, 0);
}

std::size_t ProcessGroup::start(const std::vector<std::string>& argv, const std::string& outPath,
                                const std::string& errPath) {
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const int out = ::open(outPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  const int err = ::open(errPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (out < 0 || err < 0) {
    if (out >= 0) ::close(out);
    if (err >= 0) ::close(err);
    throw std::runtime_error("cannot create log file " + errPath + ": " + std::strerror(errno));
  }
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error(std::string("cannot fork: ") + std::strerror(errno));
  if (pid == 0) {
    // Only async-signal-safe calls until exec.
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(127);
    sigset_t none;
    ::sigemptyset(&none);
    ::sigprocmask(SIG_SETMASK, &none, nullptr);
    // A Ctrl-C in the terminal goes to the launcher, which stops the children in order.
    ::setpgid(0, 0);
    const int devNull = ::open("/dev/null", O_RDONLY);
    if (devNull >= 0) ::dup2(devNull, 0);
    ::dup2(out, 1);
    ::dup2(err, 2);
    ::execv(args[0], args.data());
    const char message[] = "cannot execute the program\n";
    [[maybe_unused]] const ssize_t n = ::write(2, message, sizeof message - 1);
    ::_exit(127);
  }
  ::close(out);
  ::close(err);
  pids_.push_back(pid);
  return pids_.size() - 1;
}

std::size_t ProcessGroup::running() const {
  std::size_t n = 0;
  for (pid_t pid : pids_)
    if (pid > 0) ++n;
  return n;
}

std::optional<ChildExit> ProcessGroup::waitAny(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    for (std::size_t i = 0; i < pids_.size(); ++i) {
      if (pids_[i] <= 0) continue;
      int status = 0;
      rusage usage{};
      const pid_t done = ::wait4(pids_[i], &status, WNOHANG, &usage);
      if (done == pids_[i]) {
        pids_[i] = -1;
        return exitOf(i, status, usage);
      }
    }
    if (running() == 0 || std::chrono::steady_clock::now() >= deadline) return std::nullopt;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

std::vector<ChildExit> ProcessGroup::stopAll(std::chrono::milliseconds grace) {
  for (pid_t pid : pids_)
    if (pid > 0) ::kill(pid, SIGTERM);
  std::vector<ChildExit> exits;
  const auto deadline = std::chrono::steady_clock::now() + grace;
  while (running() > 0 && std::chrono::steady_clock::now() < deadline)
    if (auto e = waitAny(std::chrono::milliseconds(20))) exits.push_back(*e);
  for (pid_t pid : pids_)
    if (pid > 0) ::kill(pid, SIGKILL);
  while (running() > 0)
    if (auto e = waitAny(std::chrono::milliseconds(100))) exits.push_back(*e);
  return exits;
}

}  // namespace corca::cli
