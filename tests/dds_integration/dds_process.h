// Helpers for the DDS integration tests: spawn the real corca programs (fork/exec, output to
// files), wait with a timeout, signal and kill by pid, find processes of one DDS domain through
// /proc, and read a RunResult JSON line back through Protobuf's JSON mapping.
#pragma once

#include <dirent.h>
#include <fcntl.h>
#include <google/protobuf/util/json_util.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "io/proto/result.pb.h"

namespace corca::it {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

inline const std::string kSource = CORCA_SOURCE_DIR;
inline const std::string kCorca = CORCA_BIN;
inline const std::string kAgent = CORCA_AGENT_BIN;
inline const std::string kSimHost = CORCA_SIMHOST_BIN;
inline const std::string kCoordinator = CORCA_COORDINATOR_BIN;

// Generous: a loaded 2-core CI machine must not flake. Tests assert results, never timings.
inline constexpr auto kProcessTimeout = 60s;
inline constexpr auto kLaunchTimeout = 120s;

inline std::string map(const std::string& name) {
  return kSource + "/data/maps/" + name;
}
inline std::string scen(const std::string& name) {
  return kSource + "/data/scens/" + name;
}

inline std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// A fresh directory for one test's files, removed at the end unless the test failed.
class TempDir {
 public:
  explicit TempDir(const std::string& tag) {
    std::string pattern = (fs::temp_directory_path() / ("corca-it-" + tag + "-XXXXXX")).string();
    if (!::mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed");
    path_ = pattern;
  }
  ~TempDir() {
    if (::testing::Test::HasFailure()) {
      std::fprintf(stderr, "kept %s for inspection\n", path_.c_str());
      return;
    }
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const fs::path& path() const { return path_; }
  std::string operator/(const std::string& name) const { return (path_ / name).string(); }

 private:
  fs::path path_;
};

// One child process: stdout and stderr go to files; killed (SIGKILL) and reaped when destroyed.
class Child {
 public:
  Child() = default;
  Child(const std::vector<std::string>& argv, const fs::path& out, const fs::path& err)
      : out_(out), err_(err), name_(argv.empty() ? "" : argv[0]) {
    pid_ = ::fork();
    if (pid_ < 0) throw std::runtime_error("fork failed");
    if (pid_ == 0) {
      ::prctl(PR_SET_PDEATHSIG, SIGKILL);  // never outlive a crashed test binary
      const int o = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      const int e = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      const int in = ::open("/dev/null", O_RDONLY);
      if (o < 0 || e < 0 || in < 0) ::_exit(126);
      ::dup2(in, 0);
      ::dup2(o, 1);
      ::dup2(e, 2);
      if (::chdir(kSource.c_str()) != 0) ::_exit(126);
      std::vector<char*> args;
      for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
      args.push_back(nullptr);
      ::execv(args[0], args.data());
      ::_exit(127);
    }
  }
  Child(Child&& other) noexcept { *this = std::move(other); }
  Child& operator=(Child&& other) noexcept {
    if (this != &other) {
      kill();
      pid_ = std::exchange(other.pid_, -1);
      code_ = other.code_;
      out_ = std::move(other.out_);
      err_ = std::move(other.err_);
      name_ = std::move(other.name_);
    }
    return *this;
  }
  ~Child() { kill(); }

  pid_t pid() const { return pid_; }

  // Non-blocking: the exit code once it has ended (128 + signal when killed by one).
  std::optional<int> poll() {
    if (code_) return code_;
    if (pid_ <= 0) return std::nullopt;
    int status = 0;
    if (::waitpid(pid_, &status, WNOHANG) == pid_) record(status);
    return code_;
  }

  // The exit code, or nullopt when it is still running after `timeout` (then it is killed).
  std::optional<int> wait(std::chrono::milliseconds timeout = kProcessTimeout) {
    const auto deadline = Clock::now() + timeout;
    while (Clock::now() < deadline) {
      if (auto c = poll()) return c;
      std::this_thread::sleep_for(20ms);
    }
    ADD_FAILURE() << name_ << " (pid " << pid_ << ") still running after "
                  << std::chrono::duration_cast<std::chrono::seconds>(timeout).count()
                  << " s; killed. stderr:\n"
                  << stderr_text();
    kill();
    return std::nullopt;
  }

  // The exit code; -1 when it timed out (already reported as a failure).
  int exitCode(std::chrono::milliseconds timeout = kProcessTimeout) {
    return wait(timeout).value_or(-1);
  }

  void signal(int sig) const {
    if (pid_ > 0 && !code_) ::kill(pid_, sig);
  }

  void kill() {
    if (pid_ > 0 && !code_) {
      ::kill(pid_, SIGKILL);
      int status = 0;
      if (::waitpid(pid_, &status, 0) == pid_) record(status);
    }
  }

  std::string stdout_text() const { return slurp(out_); }
  std::string stderr_text() const { return slurp(err_); }

 private:
  void record(int status) {
    if (WIFEXITED(status))
      code_ = WEXITSTATUS(status);
    else if (WIFSIGNALED(status))
      code_ = 128 + WTERMSIG(status);
    else
      code_ = -1;
  }

  pid_t pid_ = -1;
  std::optional<int> code_;
  fs::path out_;
  fs::path err_;
  std::string name_;
};

struct Output {
  int code = -1;
  std::string out;
  std::string err;
};

// Runs a program to its end (or the timeout) and returns its exit code and output.
inline Output runToEnd(const std::vector<std::string>& argv, const TempDir& dir,
                       const std::string& tag, std::chrono::milliseconds timeout = kLaunchTimeout) {
  Child c(argv, dir / (tag + ".out"), dir / (tag + ".err"));
  Output o;
  o.code = c.exitCode(timeout);
  o.out = c.stdout_text();
  o.err = c.stderr_text();
  return o;
}

inline std::vector<std::string> cmdline(pid_t pid) {
  std::vector<std::string> args;
  const std::string text = slurp("/proc/" + std::to_string(pid) + "/cmdline");
  std::size_t at = 0;
  while (at < text.size()) {
    const std::size_t end = text.find('\0', at);
    args.push_back(text.substr(at, end == std::string::npos ? std::string::npos : end - at));
    if (end == std::string::npos) break;
    at = end + 1;
  }
  return args;
}

inline bool hasFlag(const std::vector<std::string>& args, const std::string& flag,
                    const std::string& value) {
  for (std::size_t i = 0; i + 1 < args.size(); ++i)
    if (args[i] == flag && args[i + 1] == value) return true;
  return false;
}

// Live (not zombie) processes whose command line has `--domain <domain>` and, when given,
// `flag value` as well.
inline std::vector<pid_t> domainProcesses(int domain, const std::string& flag = "",
                                          const std::string& value = "") {
  std::vector<pid_t> found;
  DIR* proc = ::opendir("/proc");
  if (!proc) return found;
  while (dirent* entry = ::readdir(proc)) {
    char* end = nullptr;
    const long pid = std::strtol(entry->d_name, &end, 10);
    if (pid <= 0 || *end != '\0' || pid == ::getpid()) continue;
    const std::string stat = slurp("/proc/" + std::string(entry->d_name) + "/stat");
    const std::size_t paren = stat.rfind(')');
    if (paren != std::string::npos && paren + 2 < stat.size() && stat[paren + 2] == 'Z') continue;
    const auto args = cmdline(static_cast<pid_t>(pid));
    if (!hasFlag(args, "--domain", std::to_string(domain))) continue;
    if (!flag.empty() && !hasFlag(args, flag, value)) continue;
    found.push_back(static_cast<pid_t>(pid));
  }
  ::closedir(proc);
  return found;
}

// Waits (up to `timeout`) until no process of the domain is left; returns what remains.
inline std::vector<pid_t> awaitDomainEmpty(int domain, std::chrono::milliseconds timeout = 10s) {
  const auto deadline = Clock::now() + timeout;
  for (;;) {
    auto left = domainProcesses(domain);
    if (left.empty() || Clock::now() > deadline) return left;
    std::this_thread::sleep_for(50ms);
  }
}

inline std::string describe(const std::vector<pid_t>& pids) {
  std::string text;
  for (pid_t p : pids) {
    text += std::to_string(p) + ":";
    for (const std::string& a : cmdline(p)) text += " " + a;
    text += "\n";
  }
  return text;
}

// Kills what a failed test left on its domain (only our own programs), so that one failure
// does not leave processes that disturb later tests.
inline void killDomain(int domain) {
  for (pid_t p : domainProcesses(domain)) {
    const auto args = cmdline(p);
    if (args.empty()) continue;
    const std::string& program = args[0];
    if (program == kCorca || program == kAgent || program == kSimHost || program == kCoordinator)
      ::kill(p, SIGKILL);
  }
}

// Waits until `needle` appears in the file; false after the timeout.
inline bool awaitText(const fs::path& file, const std::string& needle,
                      std::chrono::milliseconds timeout = kProcessTimeout) {
  const auto deadline = Clock::now() + timeout;
  while (Clock::now() < deadline) {
    if (slurp(file).find(needle) != std::string::npos) return true;
    std::this_thread::sleep_for(20ms);
  }
  return false;
}

// The RunResult in the last line of `text` that starts with '{'.
inline std::optional<proto::RunResult> parseResult(const std::string& text) {
  std::istringstream in(text);
  std::string line, json;
  while (std::getline(in, line))
    if (!line.empty() && line[0] == '{') json = line;
  if (json.empty()) return std::nullopt;
  proto::RunResult r;
  google::protobuf::util::JsonParseOptions options;
  options.ignore_unknown_fields = true;
  if (!google::protobuf::util::JsonStringToMessage(json, &r, options).ok()) return std::nullopt;
  return r;
}

inline std::string arrivalsText(const proto::RunResult& r) {
  std::string text;
  for (const auto& v : r.arrivals().values()) {
    if (v.has_null_value())
      text += "null ";
    else {
      std::ostringstream s;
      s.precision(17);
      s << v.number_value();
      text += s.str() + " ";
    }
  }
  return text;
}

// Lock-step determinism: a DDS run and the in-process engine agree exactly.
inline void expectSameRun(const proto::RunResult& dds, const proto::RunResult& inproc) {
  EXPECT_EQ(dds.runtime(), "dds");
  EXPECT_EQ(inproc.runtime(), "inprocess");
  EXPECT_EQ(dds.agents(), inproc.agents());
  EXPECT_EQ(dds.algo(), inproc.algo());
  EXPECT_EQ(dds.steps(), inproc.steps());
  EXPECT_EQ(dds.stop_reason(), inproc.stop_reason());
  EXPECT_EQ(dds.success(), inproc.success());
  EXPECT_EQ(dds.flowtime(), inproc.flowtime());  // exact, not near: same arithmetic
  EXPECT_EQ(dds.flowtime_partial(), inproc.flowtime_partial());
  EXPECT_EQ(dds.makespan(), inproc.makespan());
  EXPECT_EQ(arrivalsText(dds), arrivalsText(inproc));
  EXPECT_EQ(dds.collisions_agent(), inproc.collisions_agent());
  EXPECT_EQ(dds.collisions_obstacle(), inproc.collisions_obstacle());
  EXPECT_EQ(dds.arrived(), inproc.arrived());
  EXPECT_EQ(dds.corridor_conflicts(), 0);
  EXPECT_EQ(dds.lost_agents_size(), 0);
}

// The instance flags shared by `corca run`, `corca launch` and corca-coordinator.
struct Instance {
  std::string map;   // file name under data/maps
  std::string scen;  // path under data/scens
  int agents = 0;
  std::string algo;
  int maxSteps = 0;
  std::vector<std::string> extra = {};  // further run parameters, e.g. --token-protocol handshake

  std::vector<std::string> args() const {
    std::vector<std::string> a = {"--map",    it::map(map),           "--scen", it::scen(scen),
                                  "--agents", std::to_string(agents), "--algo", algo};
    if (maxSteps > 0) a.insert(a.end(), {"--max-steps", std::to_string(maxSteps)});
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  }
};

inline std::vector<std::string> concat(std::vector<std::string> a,
                                       const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// `corca run --json`: the in-process reference.
inline proto::RunResult runInProcess(const Instance& i, const TempDir& dir) {
  const Output o = runToEnd(concat({kCorca, "run", "--json"}, i.args()), dir, "inprocess");
  EXPECT_EQ(o.code, 0) << o.err;
  auto r = parseResult(o.out);
  EXPECT_TRUE(r) << "no result from corca run:\n" << o.out << o.err;
  return r.value_or(proto::RunResult{});
}

// Whether `corca run` knows the algorithm (exit 2 when it does not).
// Whether `corca launch` runs the algorithm at all: it refuses (exit 2, before starting any
// process) the ones the DDS types do not carry yet.
inline bool algoAvailable(const std::string& algo, const TempDir& dir) {
  const Output o = runToEnd(
      {kCorca, "launch", "--map", map("gap-64-64.map"), "--scen", scen("gap/gap-64-64-1.scen"),
       "--agents", "1", "--algo", algo, "--max-steps", "1", "--domain", "232"},
      dir, "probe-" + algo, 60s);
  return o.code != 2;
}

inline std::vector<std::string> launchArgs(const Instance& i, int domain,
                                           const std::vector<std::string>& extra = {}) {
  return concat(concat({kCorca, "launch", "--json", "--domain", std::to_string(domain)}, i.args()),
                extra);
}

// Kills leftovers of a test's domain on the way out, pass or fail.
class DomainGuard {
 public:
  explicit DomainGuard(int domain) : domain_(domain) { killDomain(domain_); }
  ~DomainGuard() { killDomain(domain_); }

 private:
  int domain_;
};

}  // namespace corca::it
