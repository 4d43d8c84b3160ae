#include "tools/corca/sweep/subprocess.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>
#ifdef __linux__
#include <sys/prctl.h>
#endif

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace corca::cli {
namespace {

using Clock = std::chrono::steady_clock;

class Fd {
 public:
  Fd() = default;
  explicit Fd(int fd) : fd_(fd) {}
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  ~Fd() { reset(); }
  int get() const { return fd_; }
  void reset(int fd = -1) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = fd;
  }

 private:
  int fd_ = -1;
};

bool makePipe(Fd& read, Fd& write) {
  int fds[2];
  // CLOEXEC: children forked concurrently by other threads must not inherit this pipe, or our
  // read end would not see EOF until they exit.
  if (::pipe2(fds, O_CLOEXEC) != 0) return false;
  read.reset(fds[0]);
  write.reset(fds[1]);
  return true;
}

// Only async-signal-safe calls between fork and exec: the parent may be multithreaded.
[[noreturn]] void execChild(const char* program, char* const* argv, int outFd, int errFd,
                            int execErrFd, pid_t parent) {
  ::setpgid(0, 0);
#ifdef __linux__
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  // The parent may have died before prctl took effect.
  if (::getppid() != parent) ::_exit(127);
#else
  (void)parent;
#endif
  sigset_t none;
  ::sigemptyset(&none);
  ::sigprocmask(SIG_SETMASK, &none, nullptr);
  struct sigaction dfl {};
  dfl.sa_handler = SIG_DFL;
  ::sigaction(SIGPIPE, &dfl, nullptr);
  const int devNull = ::open("/dev/null", O_RDONLY);
  if (devNull >= 0) ::dup2(devNull, 0);
  ::dup2(outFd, 1);
  ::dup2(errFd, 2);
  ::execv(program, argv);
  const int error = errno;
  [[maybe_unused]] const ssize_t n = ::write(execErrFd, &error, sizeof error);
  ::_exit(127);
}

// Returns false at EOF or on a read error. keep == 0: keep everything.
bool drain(int fd, std::string& into, std::size_t keep) {
  char buffer[8192];
  const ssize_t n = ::read(fd, buffer, sizeof buffer);
  if (n < 0 && (errno == EINTR || errno == EAGAIN)) return true;
  if (n <= 0) return false;
  into.append(buffer, static_cast<std::size_t>(n));
  // Trim in large chunks so a chatty child does not cost a copy per read.
  if (keep > 0 && into.size() > 2 * keep) into.erase(0, into.size() - keep);
  return true;
}

}  // namespace

SubprocessResult runSubprocess(const std::vector<std::string>& argv,
                               const SubprocessOptions& options) {
  SubprocessResult result;
  const auto start = Clock::now();
  std::vector<char*> cargv;
  for (const std::string& a : argv) cargv.push_back(const_cast<char*>(a.c_str()));
  cargv.push_back(nullptr);

  Fd outRead, outWrite, errRead, errWrite, execErrRead, execErrWrite;
  if (argv.empty() || !makePipe(outRead, outWrite) || !makePipe(errRead, errWrite) ||
      !makePipe(execErrRead, execErrWrite)) {
    result.spawnError =
        argv.empty() ? "empty command" : std::string("pipe: ") + std::strerror(errno);
    return result;
  }
  const std::string& program = options.program.empty() ? argv[0] : options.program;
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) {
    result.spawnError = std::string("fork: ") + std::strerror(errno);
    return result;
  }
  if (pid == 0)
    execChild(program.c_str(), cargv.data(), outWrite.get(), errWrite.get(), execErrWrite.get(),
              parent);

  // Also from this side, so a kill of the group right away cannot miss the child.
  ::setpgid(pid, pid);
  outWrite.reset();
  errWrite.reset();
  execErrWrite.reset();
  int execError = 0;
  ssize_t n;
  do n = ::read(execErrRead.get(), &execError, sizeof execError);
  while (n < 0 && errno == EINTR);
  if (n == static_cast<ssize_t>(sizeof execError)) {
    int status;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    result.spawnError = "cannot execute " + program + ": " + std::strerror(execError);
    return result;
  }
  result.started = true;

  const auto deadline = start + std::chrono::duration_cast<Clock::duration>(options.timeLimit);
  auto killAt = Clock::time_point::max();
  auto exitedAt = Clock::time_point::max();
  bool exited = false;
  bool outOpen = true;
  bool errOpen = true;
  bool killed = false;
  const auto killGroup = [&] {
    if (!killed) ::kill(-pid, SIGKILL);
    killed = true;
  };
  while (true) {
    const auto now = Clock::now();
    if (!exited && !result.timedOut && now >= deadline) {
      result.timedOut = true;
      killGroup();
    }
    if (!result.cancelled && options.cancelSignal != nullptr && options.cancelSignal->load() != 0) {
      result.cancelled = true;
      ::kill(-pid, options.cancelSignal->load());
      killAt = now + std::chrono::duration_cast<Clock::duration>(options.cancelGrace);
    }
    if (now >= killAt) killGroup();
    // Something outside the group may hold the pipes open; do not wait for it forever.
    if (exited && ((!outOpen && !errOpen) || now - exitedAt > std::chrono::seconds(1))) break;

    pollfd fds[2];
    nfds_t count = 0;
    if (outOpen) fds[count++] = {outRead.get(), POLLIN, 0};
    if (errOpen) fds[count++] = {errRead.get(), POLLIN, 0};
    // Short waits keep timeouts and cancellation prompt without a wake-up pipe.
    if (::poll(fds, count, 50) > 0) {
      for (nfds_t k = 0; k < count; ++k) {
        if (fds[k].revents == 0) continue;
        if (fds[k].fd == outRead.get()) {
          outOpen = drain(outRead.get(), result.out, 0);
        } else {
          errOpen = drain(errRead.get(), result.err, options.stderrKeep);
        }
      }
    }
    if (!exited) {
      siginfo_t info{};
      // WNOWAIT leaves the zombie in place, so its process group id cannot be reused before
      // we kill whatever it left behind.
      if (::waitid(P_PID, static_cast<id_t>(pid), &info, WEXITED | WNOHANG | WNOWAIT) == 0 &&
          info.si_pid != 0) {
        exited = true;
        exitedAt = Clock::now();
        killGroup();
      }
    }
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFEXITED(status)) result.exitCode = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) result.signal = WTERMSIG(status);
  if (result.err.size() > options.stderrKeep)
    result.err.erase(0, result.err.size() - options.stderrKeep);
  result.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return result;
}

}  // namespace corca::cli
