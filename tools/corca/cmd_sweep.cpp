// `corca sweep`: many `corca run` children over maps x agents x instances x algorithms, each under
// a time limit, one JSON line per run appended to a results file that a rerun resumes from. This
// file wires the flags to the parts in tools/corca/sweep/.
#include <signal.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <thread>

#include "io/flags/output_flags.h"
#include "io/process/stop_signals.h"
#include "tools/corca/command.h"
#include "tools/corca/sweep/child_argv.h"
#include "tools/corca/sweep/child_result.h"
#include "tools/corca/sweep/progress.h"
#include "tools/corca/sweep/result_line.h"
#include "tools/corca/sweep/results_file.h"
#include "tools/corca/sweep/run_flags_check.h"
#include "tools/corca/sweep/subprocess.h"
#include "tools/corca/sweep/sweep_plan.h"
#include "tools/corca/sweep/worker_pool.h"

namespace corca::cli {
namespace {

struct SweepFlags {
  std::string sweepFile;
  std::optional<std::string> maps, agents, instances, algos, jobs, timeLimit, maxSteps, runtime;
  int domainBase = 100;
  std::vector<std::string> scenPatterns;
  std::string out;
  std::vector<std::string> passthrough;
  std::optional<std::string> fault;
};

int runSweep(SweepFlags flags) {
  // Every run under the same faults: a run flag like any other.
  if (flags.fault) {
    flags.passthrough.push_back("--fault");
    flags.passthrough.push_back(*flags.fault);
  }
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
  if (!checkRunFlags(flags.passthrough, std::cerr)) return kExitUsage;
  std::vector<PlannedRun> runs;
  try {
    runs = expandSweep(spec);
  } catch (const std::invalid_argument& e) {
    std::cerr << "corca sweep: " << e.what() << "\n";
    return kExitUsage;
  }

  // --out is appended to (resumable), so it is not replaced atomically; but it must be writable
  // before the first run, and must not be one of the sweep's inputs.
  std::vector<std::string> inputs = spec.maps;
  if (!flags.sweepFile.empty()) inputs.push_back(flags.sweepFile);
  for (const PlannedRun& run : runs) inputs.push_back(run.scenPath);
  flags::checkOutputs({{"--out", flags.out}}, inputs);
  const RecordedRuns recorded = readRecordedRuns(flags.out);
  for (const std::string& m : recorded.malformed)
    std::cerr << "corca sweep: " << flags.out << ":" << m << "; line ignored\n";
  std::vector<PlannedRun> pending;
  for (PlannedRun& run : runs)
    if (!recorded.keys.contains(run.key())) pending.push_back(std::move(run));
  const std::size_t skipped = runs.size() - pending.size();

  ResultsFile out(flags.out);
  if (recorded.endsWithoutNewline && !out.append("\n"))
    throw std::runtime_error("cannot write " + flags.out);

  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const int jobs = spec.jobs > 0 ? spec.jobs : static_cast<int>(cores);
  std::fprintf(stderr, "corca sweep: planned %zu, already in %s %zu, to run %zu, jobs %d\n",
               runs.size(), flags.out.c_str(), skipped, pending.size(), jobs);

  const process::StopSignals signals;
  const process::IgnoredBrokenPipe brokenPipe;  // progress goes to stderr, maybe to `| head`
  Progress progress(pending.size(), jobs);
  std::mutex mutex;  // guards the output file, progress and firstError
  std::string firstError;
  SubprocessOptions options;
  options.timeLimit = std::chrono::duration<double>(spec.timeLimit);
  // Workers forward a stop to their children.
  options.cancelSignal = &process::StopSignals::signal();
  // Not a path: every run uses this very build even if the binary is rebuilt mid-sweep.
  options.program = "/proc/self/exe";
  const std::string self = selfPath();
  runWorkers(pending.size(), jobs, process::StopSignals::signal(),
             [&](std::size_t index, int slot) {
               const PlannedRun& run = pending[index];
               const SubprocessResult result = runSubprocess(
                   childArgv(self, run, spec, flags.passthrough, flags.domainBase + slot), options);
               // An interrupted run is not a result; leaving it out lets the resumed sweep redo it.
               if (result.cancelled) return false;
               const ChildVerdict verdict = judgeChild(result);
               std::string line;
               try {
                 line = resultLine(run, spec.runtime, jobs, result, verdict) + "\n";
               } catch (const std::exception& e) {
                 const std::lock_guard lock(mutex);
                 if (firstError.empty()) firstError = e.what();
                 return true;
               }
               const std::lock_guard lock(mutex);
               if (!out.append(line)) {
                 if (firstError.empty())
                   firstError = "cannot write " + flags.out + ": " + std::strerror(errno);
                 // Without the results file there is no point in running more.
                 process::StopSignals::request(SIGTERM);
                 return false;
               }
               progress.record(verdict.outcome, verdict.solved, result.seconds);
               return true;
             });

  progress.finish(skipped);
  if (!firstError.empty()) throw std::runtime_error(firstError);
  if (const int signal = process::StopSignals::signal().load(); signal != 0) {
    std::fprintf(stderr, "corca sweep: interrupted by %s; rerun the same command to resume\n",
                 signal == SIGINT ? "SIGINT" : "SIGTERM");
    return exitBySignal(signal);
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
  app.add_option("--fault", flags->fault,
                 "Network faults for every run (corca run --fault; docs/resilience.md)")
      ->type_name("SPEC");
  app.add_option("run-flags", flags->passthrough,
                 "After --: run parameters passed to every corca run (e.g. -- --radius 0.4)");
  c.run = [flags] { return runSweep(*flags); };
  return c;
}

}  // namespace corca::cli
