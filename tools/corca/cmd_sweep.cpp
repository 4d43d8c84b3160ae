// `corca sweep`: many `corca run` children over maps x agents x instances x algorithms, each under
// a time limit, one JSON line per run appended to a results file that a rerun resumes from.
#include <fcntl.h>
#include <google/protobuf/struct.pb.h>
#include <google/protobuf/util/json_util.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <thread>

#include "io/result_io.h"
#include "tools/corca/command.h"
#include "io/flags/param_flags.h"
#include "tools/corca/subprocess.h"
#include "tools/corca/sweep/sweep_plan.h"

namespace corca::cli {
namespace {

constexpr std::size_t kStderrTail = 500;
constexpr int kPlainProgressEvery = 10;

// Set from the signal handler; workers poll it and forward it to their children.
std::atomic<int> gCancelSignal{0};
static_assert(std::atomic<int>::is_always_lock_free);

extern "C" void onCancelSignal(int signal) {
  int none = 0;
  gCancelSignal.compare_exchange_strong(none, signal);
}

class CancelSignals {
 public:
  CancelSignals() {
    struct sigaction action {};
    action.sa_handler = onCancelSignal;
    sigemptyset(&action.sa_mask);
    ::sigaction(SIGINT, &action, &oldInt_);
    ::sigaction(SIGTERM, &action, &oldTerm_);
    // Progress goes to stderr; a reader that goes away (`| head`) must not kill a long sweep.
    struct sigaction ignore {};
    ignore.sa_handler = SIG_IGN;
    sigemptyset(&ignore.sa_mask);
    ::sigaction(SIGPIPE, &ignore, &oldPipe_);
  }
  ~CancelSignals() {
    ::sigaction(SIGINT, &oldInt_, nullptr);
    ::sigaction(SIGTERM, &oldTerm_, nullptr);
    ::sigaction(SIGPIPE, &oldPipe_, nullptr);
  }
  CancelSignals(const CancelSignals&) = delete;
  CancelSignals& operator=(const CancelSignals&) = delete;

 private:
  struct sigaction oldInt_ {};
  struct sigaction oldTerm_ {};
  struct sigaction oldPipe_ {};
};

struct SweepFlags {
  std::string sweepFile;
  std::optional<std::string> maps, agents, instances, algos, jobs, timeLimit, maxSteps, runtime;
  int domainBase = 100;
  std::vector<std::string> scenPatterns;
  std::string out;
  std::vector<std::string> passthrough;
};

// The flags after -- go to every child: checked once here, so that a typo fails the sweep rather
// than every run, and refused where the sweep sets them itself.
bool checkPassthrough(const std::vector<std::string>& args) {
  CLI::App probe{"corca run flags"};
  if (!args.empty() && (args.front().empty() || args.front()[0] != '-')) {
    std::cerr << "corca sweep: unexpected argument '" << args.front()
              << "' (flags for every run go after --)\n";
    return false;
  }
  ParamFlags params;
  params.addTo(probe);
  std::vector<std::string> reversed(args.rbegin(), args.rend());
  try {
    probe.parse(reversed);
  } catch (const CLI::ParseError& e) {
    std::cerr << "corca sweep: run flags after --: " << e.what()
              << " (only run parameters such as --radius or --config; the sweep sets --map, "
                 "--scen, --agents, --algo, --max-steps and --json itself)\n";
    return false;
  }
  for (const auto& [own, instead] :
       {std::pair{"--algo", "--algos"}, {"--max-steps", "--max-steps"}}) {
    if (probe.count(own) > 0) {
      std::cerr << "corca sweep: give " << own << " as " << instead
                << " before --, not as a run flag\n";
      return false;
    }
  }
  // Bad values (or a bad --config) are caught once here rather than once per run.
  params.resolve();
  return true;
}

std::string validUtf8Tail(const std::string& text, std::size_t keep) {
  std::size_t begin = text.size() > keep ? text.size() - keep : 0;
  while (begin < text.size() && (static_cast<unsigned char>(text[begin]) & 0xC0) == 0x80) ++begin;
  std::string tail = text.substr(begin);
  // Protobuf refuses to print a string that is not UTF-8; a child's stderr need not be.
  for (std::size_t i = 0; i < tail.size();) {
    const auto c = static_cast<unsigned char>(tail[i]);
    const std::size_t length = c < 0x80           ? 1
                               : (c >> 5) == 0x6  ? 2
                               : (c >> 4) == 0xE  ? 3
                               : (c >> 3) == 0x1E ? 4
                                                  : 0;
    bool ok = length > 0 && i + length <= tail.size();
    for (std::size_t k = 1; ok && k < length; ++k)
      ok = (static_cast<unsigned char>(tail[i + k]) & 0xC0) == 0x80;
    if (!ok) {
      tail[i++] = '?';
    } else {
      i += length;
    }
  }
  return tail;
}

// The result the child printed: the last stdout line that parses as a RunResult.
std::optional<proto::RunResult> childResult(const std::string& out) {
  google::protobuf::util::JsonParseOptions options;
  // Tolerates a child whose schema has grown; what it adds is dropped, not fatal.
  options.ignore_unknown_fields = true;
  std::size_t end = out.size();
  while (end > 0) {
    const auto start = out.rfind('\n', end - 1);
    const std::size_t from = start == std::string::npos ? 0 : start + 1;
    const std::string line = out.substr(from, end - from);
    if (line.find('{') != std::string::npos) {
      proto::RunResult result;
      if (google::protobuf::util::JsonStringToMessage(line, &result, options).ok()) return result;
    }
    if (start == std::string::npos) break;
    end = start;
  }
  return std::nullopt;
}

enum class Outcome { kOk, kTimeout, kCrash, kError };

const char* outcomeName(Outcome o) {
  switch (o) {
    case Outcome::kOk:
      return "ok";
    case Outcome::kTimeout:
      return "timeout";
    case Outcome::kCrash:
      return "crash";
    case Outcome::kError:
      return "error";
  }
  return "error";
}

// Extra top-level fields in a fixed order. google::protobuf::Struct would print them in hash
// order, different on every line; so each value is printed by Protobuf (which does the escaping)
// and joined under keys that are plain identifiers of ours.
class JsonFields {
 public:
  void add(const char* key, const google::protobuf::Value& value) {
    std::string json;
    if (!google::protobuf::util::MessageToJsonString(value, &json).ok())
      throw std::runtime_error(std::string("cannot print field ") + key + " as JSON");
    body_ += (body_.empty() ? "\"" : ",\"") + std::string(key) + "\":" + json;
  }
  void add(const char* key, const std::string& s) {
    google::protobuf::Value value;
    value.set_string_value(s);
    add(key, value);
  }
  void add(const char* key, double number) {
    google::protobuf::Value value;
    value.set_number_value(number);
    add(key, value);
  }
  void addNull(const char* key) {
    google::protobuf::Value value;
    value.set_null_value(google::protobuf::NULL_VALUE);
    add(key, value);
  }
  // `object` is a JSON object printed by Protobuf, so its last character closes it.
  std::string appendedTo(std::string object) const {
    if (body_.empty()) return object;
    object.pop_back();
    return object + (object.size() > 1 ? "," : "") + body_ + "}";
  }

 private:
  std::string body_;
};

std::string resultLine(const PlannedRun& run, const std::string& runtime, int jobs,
                       const SubprocessResult& r, Outcome& outcome, bool& solved) {
  std::optional<proto::RunResult> parsed = r.started ? childResult(r.out) : std::nullopt;
  std::string sweepError;
  if (!r.started) {
    outcome = Outcome::kError;
    sweepError = r.spawnError;
  } else if (r.timedOut) {
    outcome = Outcome::kTimeout;
  } else if (r.signal != 0) {
    outcome = Outcome::kCrash;
  } else if (r.exitCode != 0) {
    outcome = Outcome::kError;
  } else if (!parsed) {
    outcome = Outcome::kError;
    sweepError = "the run printed no JSON result";
  } else {
    outcome = Outcome::kOk;
  }
  solved = outcome == Outcome::kOk && parsed->success();
  JsonFields extra;
  std::string base = "{}";
  if (parsed) {
    // The planned identity wins over what the child says, so resuming always finds the line.
    parsed->set_map(fileName(run.mapPath));
    parsed->set_scen(fileName(run.scenPath));
    parsed->set_agents(run.agents);
    parsed->set_algo(run.algo);
    if (parsed->version().empty()) parsed->set_version(CORCA_VERSION);
    base = io::toJson(*parsed);
  } else {
    // Not a RunResult with zeros: a run that produced nothing must not look like a poor result.
    extra.add("version", std::string(CORCA_VERSION));
    extra.add("map", fileName(run.mapPath));
    extra.add("scen", fileName(run.scenPath));
    extra.add("agents", static_cast<double>(run.agents));
    extra.add("algo", run.algo);
    extra.add("runtime", runtime);
  }
  extra.add("instance", static_cast<double>(run.instance));
  extra.add("map_path", run.mapPath);
  extra.add("scen_path", run.scenPath);
  extra.add("sweep_status", std::string(outcomeName(outcome)));
  // Wall-clock timings of runs that shared the machine are not step times; this says how many did.
  extra.add("sweep_jobs", static_cast<double>(jobs));
  if (outcome != Outcome::kOk) {
    if (r.started && r.signal == 0) {
      extra.add("exit_code", static_cast<double>(r.exitCode));
    } else {
      extra.addNull("exit_code");
    }
    if (r.signal != 0) {
      extra.add("signal", static_cast<double>(r.signal));
    } else {
      extra.addNull("signal");
    }
    extra.add("stderr", validUtf8Tail(r.err, kStderrTail));
    if (!sweepError.empty()) extra.add("sweep_error", sweepError);
  }
  return extra.appendedTo(base);
}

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

class Progress {
 public:
  Progress(std::size_t total, int jobs) : total_(total), jobs_(jobs), tty_(::isatty(2) == 1) {}

  // `solved`: the run ended with every agent at its goal (an ok run may still be unsolved).
  void record(Outcome outcome, bool solved, double seconds) {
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
    if (tty_) {
      std::fprintf(stderr, "\r%s\x1b[K", line(true).c_str());
    } else if (done_ % kPlainProgressEvery == 0 || done_ == total_) {
      std::fprintf(stderr, "corca sweep: %s\n", line(false).c_str());
    }
    std::fflush(stderr);
  }

  void finish(std::size_t skipped) {
    if (tty_ && done_ > 0) std::fputc('\n', stderr);
    std::fprintf(stderr,
                 "corca sweep: done %zu, skipped %zu (already present), ok %zu (of which unsolved "
                 "%zu), timeouts %zu, crashes %zu, errors %zu\n",
                 done_, skipped, ok_, unsolved_, timeouts_, crashes_, errors_);
  }

 private:
  std::string line(bool bar) const {
    std::string s;
    if (bar) {
      constexpr std::size_t kWidth = 30;
      const std::size_t filled = total_ == 0 ? kWidth : done_ * kWidth / total_;
      s = "[" + std::string(filled, '#') + std::string(kWidth - filled, '.') + "] ";
    }
    s += std::to_string(done_) + "/" + std::to_string(total_) + " runs, " +
         std::to_string(done_ - ok_) + " failed, " + std::to_string(unsolved_) + " unsolved";
    const std::size_t left = total_ - done_;
    if (left > 0 && done_ > 0) {
      // Runs go jobs at a time, so the remaining ones take their mean duration per batch.
      const double parallel =
          static_cast<double>(std::min<std::size_t>(left, static_cast<std::size_t>(jobs_)));
      s += ", ETA " + formatDuration(seconds_ / static_cast<double>(done_) *
                                     static_cast<double>(left) / parallel);
    }
    return s;
  }

  std::size_t total_;
  int jobs_;
  bool tty_;
  std::size_t done_ = 0, ok_ = 0, timeouts_ = 0, crashes_ = 0, errors_ = 0, unsolved_ = 0;
  double seconds_ = 0.0;
};

bool writeAll(int fd, const std::string& data) {
  std::size_t written = 0;
  while (written < data.size()) {
    const ssize_t n = ::write(fd, data.data() + written, data.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    written += static_cast<std::size_t>(n);
  }
  return true;
}

// For `ps` and error messages; the program executed is always /proc/self/exe.
std::string selfPath() {
  std::error_code error;
  const auto path = std::filesystem::read_symlink("/proc/self/exe", error);
  return error ? std::string("corca") : path.string();
}

// The one place that says how a run is carried out: `corca run` in-process, or `corca launch`
// over DDS on a domain of its own per worker, so concurrent runs never meet.
std::vector<std::string> childArgv(const std::string& self, const PlannedRun& run,
                                   const SweepSpec& spec,
                                   const std::vector<std::string>& passthrough, int domain) {
  const bool dds = spec.runtime == "dds";
  std::vector<std::string> argv = {
      self,       dds ? "launch" : "run",     "--map",  run.mapPath, "--scen", run.scenPath,
      "--agents", std::to_string(run.agents), "--algo", run.algo,    "--json"};
  if (dds) {
    argv.push_back("--domain");
    argv.push_back(std::to_string(domain));
  }
  if (spec.maxSteps) {
    argv.push_back("--max-steps");
    argv.push_back(std::to_string(*spec.maxSteps));
  }
  argv.insert(argv.end(), passthrough.begin(), passthrough.end());
  return argv;
}

int runSweep(const SweepFlags& flags) {
  SweepSpec spec;
  if (!flags.sweepFile.empty()) loadSweepFile(flags.sweepFile, spec);  // InputError: exit 3
  const std::pair<const char*, const std::optional<std::string>*> settings[] = {
      {"maps", &flags.maps},          {"agents", &flags.agents},  {"instances", &flags.instances},
      {"algos", &flags.algos},        {"jobs", &flags.jobs},      {"time-limit", &flags.timeLimit},
      {"max-steps", &flags.maxSteps}, {"runtime", &flags.runtime}};
  try {
    for (const auto& [key, value] : settings) {
      if (value->has_value()) applySetting(spec, key, **value);
    }
    for (const std::string& pattern : flags.scenPatterns)
      applySetting(spec, "scen-pattern", pattern);
  } catch (const std::invalid_argument& e) {
    std::cerr << "corca sweep: " << e.what() << "\n"
              << "Run with --help for more information.\n";
    return kExitUsage;
  }
  if (!checkPassthrough(flags.passthrough)) return kExitUsage;
  std::vector<PlannedRun> runs;
  try {
    runs = expandSweep(spec);
  } catch (const std::invalid_argument& e) {
    std::cerr << "corca sweep: " << e.what() << "\n";
    return kExitUsage;
  }

  const RecordedRuns recorded = readRecordedRuns(flags.out);
  for (const std::string& m : recorded.malformed)
    std::cerr << "corca sweep: " << flags.out << ":" << m << "; line ignored\n";
  std::vector<PlannedRun> pending;
  for (PlannedRun& run : runs)
    if (!recorded.keys.contains(run.key())) pending.push_back(std::move(run));
  const std::size_t skipped = runs.size() - pending.size();

  const int fd = ::open(flags.out.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error("cannot open " + flags.out + ": " + std::strerror(errno));
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } const closer{fd};
  if (recorded.endsWithoutNewline && !writeAll(fd, "\n"))
    throw std::runtime_error("cannot write " + flags.out);

  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const int jobs = spec.jobs > 0 ? spec.jobs : static_cast<int>(cores);
  std::fprintf(stderr, "corca sweep: planned %zu, already in %s %zu, to run %zu, jobs %d\n",
               runs.size(), flags.out.c_str(), skipped, pending.size(), jobs);

  gCancelSignal = 0;
  const CancelSignals handlers;
  Progress progress(pending.size(), jobs);
  std::mutex mutex;  // guards the output file, progress and firstError
  std::string firstError;
  std::atomic<std::size_t> next{0};
  SubprocessOptions options;
  options.timeLimit = std::chrono::duration<double>(spec.timeLimit);
  options.cancelSignal = &gCancelSignal;
  // Not a path: every run uses this very build even if the binary is rebuilt mid-sweep.
  options.program = "/proc/self/exe";
  const std::string self = selfPath();
  const auto worker = [&](int slot) {
    while (gCancelSignal.load() == 0) {
      const std::size_t index = next++;
      if (index >= pending.size()) return;
      const PlannedRun& run = pending[index];
      const SubprocessResult result = runSubprocess(
          childArgv(self, run, spec, flags.passthrough, flags.domainBase + slot), options);
      // An interrupted run is not a result; leaving it out lets the resumed sweep redo it.
      if (result.cancelled) return;
      Outcome outcome;
      bool solved = false;
      std::string line;
      try {
        line = resultLine(run, spec.runtime, jobs, result, outcome, solved) + "\n";
      } catch (const std::exception& e) {
        const std::lock_guard lock(mutex);
        if (firstError.empty()) firstError = e.what();
        continue;
      }
      const std::lock_guard lock(mutex);
      if (!writeAll(fd, line)) {
        if (firstError.empty())
          firstError = "cannot write " + flags.out + ": " + std::strerror(errno);
        // Without the results file there is no point in running more.
        gCancelSignal = SIGTERM;
        return;
      }
      progress.record(outcome, solved, result.seconds);
    }
  };
  std::vector<std::thread> threads;
  const std::size_t workers = std::min(pending.size(), static_cast<std::size_t>(jobs));
  for (std::size_t k = 0; k < workers; ++k) threads.emplace_back(worker, static_cast<int>(k));
  for (std::thread& t : threads) t.join();

  progress.finish(skipped);
  if (!firstError.empty()) throw std::runtime_error(firstError);
  if (const int signal = gCancelSignal.load(); signal != 0) {
    std::fprintf(stderr, "corca sweep: interrupted by %s; rerun the same command to resume\n",
                 signal == SIGINT ? "SIGINT" : "SIGTERM");
    return 128 + signal;
  }
  return kExitOk;
}

}  // namespace

Command addSweepCommand(CLI::App& parent) {
  auto flags = std::make_shared<SweepFlags>();
  Command c;
  c.app = parent.add_subcommand(
      "sweep",
      "Run maps x agents x instances x algorithms as `corca run` children, appending one JSON line "
      "per run to --out (resumable)");
  CLI::App& app = *c.app;
  app.add_option("--sweep", flags->sweepFile,
                 "Sweep file of `key = value` lines (maps, scen_pattern, agents, instances, algos, "
                 "jobs, time_limit, max_steps, runtime); flags override it")
      ->check(CLI::ExistingFile);
  app.add_option("--maps", flags->maps, "Map files, comma-separated")->type_name("PATHS");
  app.add_option("--scen-pattern", flags->scenPatterns,
                 std::string("Scenario path with {map} (map file stem) and {i} (instance); "
                             "STEM=PATTERN for one map only; repeatable (") +
                     kDefaultScenPattern + ")")
      ->type_name("PATTERN")
      ->allow_extra_args(false);
  app.add_option("--agents", flags->agents, "Agent counts: 10,50,100 or 10-100:10")
      ->type_name("LIST");
  app.add_option("--instances", flags->instances, "Instance numbers: 1-25 or 1,3,5")
      ->type_name("LIST");
  app.add_option("--algos", flags->algos, "Algorithms, comma-separated (see corca run --algo)")
      ->type_name("LIST");
  app.add_option("--jobs", flags->jobs, "Runs at once (number of cores)")->type_name("INT");
  app.add_option("--out", flags->out, "Results file, one JSON line per run, appended to")
      ->required()
      ->type_name("FILE");
  app.add_option("--time-limit", flags->timeLimit, "Wall-clock limit per run, s (600)")
      ->type_name("SECONDS");
  app.add_option("--max-steps", flags->maxSteps, "Step limit per run (corca run's default)")
      ->type_name("INT");
  app.add_option("--runtime", flags->runtime,
                 "inprocess (default), or dds: every run through corca launch, identical results")
      ->type_name("NAME");
  app.add_option("--domain-base", flags->domainBase,
                 "With --runtime dds: worker k uses DDS domain base + k")
      ->check(CLI::Range(0, 200));
  app.add_option("run-flags", flags->passthrough,
                 "After --: run parameters passed to every corca run (e.g. -- --radius 0.4)");
  c.run = [flags] { return runSweep(*flags); };
  return c;
}

}  // namespace corca::cli
