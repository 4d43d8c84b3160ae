// `corca launch`: a whole distributed run on this machine (docs/dds-runtime.md): the
// coordinator, the sim host and the agent processes, each a real process on real Fast DDS,
// isolated on their own domain. Prints the sim host's result; Ctrl-C stops every child.
#include <google/protobuf/text_format.h>
#include <google/protobuf/util/json_util.h>
#include <spdlog/fmt/fmt.h>
#include <stdlib.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>

#include "common/config/behaviour.h"
#include "common/faults/fault_parse.h"
#include "dds/bus_flags.h"
#include "dds/robot_flags.h"
#include "dds/security_names.h"
#include "io/config_io.h"
#include "io/flags/instance_flags.h"
#include "io/flags/output_flags.h"
#include "io/flags/param_flags.h"
#include "io/instance.h"
#include "io/map_files.h"
#include "io/plan_io.h"
#include "io/process/stop_signals.h"
#include "io/result_io.h"
#include "tools/corca/command.h"
#include "tools/corca/process_group.h"
#include "tools/corca/render.h"

namespace corca::cli {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct LaunchFlags {
  flags::InstanceFlags instance;
  flags::ParamFlags params;
  dds::ProcessFlags process;
  dds::RobotFlags robot;
  std::string plan;
  int agentsPerProcess = 1;
  bool realtime = false;
  std::string clock = "lockstep";
  std::string base = "holonomic";
  double speed = 1.0;
  bool tolerateLoss = false;
  bool json = false;
  std::string resultPath;
  std::string logDir;
  std::string record;
  int recordEvery = 1;
  std::string picture;
  std::string security;  // `corca keys` folder: each child gets its own subfolder
};

std::string readAll(const fs::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The last non-empty line a child wrote to stderr: its one-line error (CLI11's pointer to --help
// after a usage error says nothing about what was wrong).
std::string lastLine(const fs::path& path) {
  std::istringstream in(readAll(path));
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty() && line != "Run with --help for more information.") last = line;
  return last;
}

fs::path siblingProgram(const char* name) {
  const fs::path self = fs::read_symlink("/proc/self/exe");
  const fs::path program = self.parent_path() / name;
  if (!fs::exists(program))
    throw std::runtime_error(std::string("cannot find ") + name + " next to " + self.string());
  return program;
}

void printSummary(const proto::RunResult& r, double peakRssMb, std::size_t agentProcesses) {
  std::printf("%s on %s (%s), %d agents over DDS: %s after %d steps (%s)\n", r.algo().c_str(),
              r.map().c_str(), r.scen().c_str(), r.agents(), r.success() ? "SOLVED" : "NOT SOLVED",
              r.steps(), r.stop_reason().c_str());
  if (!r.stop_detail().empty()) std::printf("  %s\n", r.stop_detail().c_str());
  std::printf("  arrived %d/%d  flowtime %.1f s%s  makespan %.1f s\n", r.arrived(), r.agents(),
              r.flowtime(), r.flowtime_partial() ? " (arrived agents only)" : "", r.makespan());
  std::printf("  collisions: agent-agent %d, agent-obstacle %d; corridor conflicts %d\n",
              r.collisions_agent(), r.collisions_obstacle(), r.corridor_conflicts());
  std::printf(
      "  %zu agent processes; first step %.2f s after launch; %.0f steps/s "
      "(%.3f ms/step, %.3f ms CPU/step); agent peak RSS %.1f MB\n",
      agentProcesses, r.startup_s(), r.step_ms_mean() > 0 ? 1e3 / r.step_ms_mean() : 0.0,
      r.step_ms_mean(), r.steps() > 0 ? 1e3 * r.runtime_cpu_s() / r.steps() : 0.0, peakRssMb);
  if (r.has_realtime()) {
    const proto::RealtimeSummary& t = r.realtime();
    std::printf(
        "  wall clock x%g: %lld cycles, %lld deadline misses; cycle start lag p50 %.2f ms, p99 "
        "%.2f ms; neighbour state age p99 %.0f ms; closest centres %.3f m; contact episodes "
        "%d; world lag at most %.1f ms\n",
        t.speed(), static_cast<long long>(t.cycles()), static_cast<long long>(t.deadline_misses()),
        t.start_lag_p50_ms(), t.start_lag_p99_ms(), t.state_age_p99_ms(), t.min_separation(),
        t.contacts(), t.world_lag_max_ms());
  }
}

class Launch {
 public:
  explicit Launch(const LaunchFlags& flags) : flags_(flags) {}

  int run() {
    const auto launched = Clock::now();
    if (flags_.realtime && flags_.clock == "wall")
      throw flags::UsageError("--realtime paces lock-step; --clock wall runs in real time already");
    if (flags_.base != "holonomic" && flags_.clock != "wall")
      throw flags::UsageError("--base diff-drive needs --clock wall");
    if (const auto robot = dds::robotArgs(flags_.robot); !robot.empty() && flags_.clock != "wall")
      throw flags::UsageError(robot.front() +
                              " needs --clock wall (robots are lock-step's bodies)");
    if (flags_.speed != 1.0 && !flags_.realtime && flags_.clock != "wall")
      throw flags::UsageError("--speed needs --realtime or --clock wall");
    flags::checkPicturePath({"--picture", flags_.picture});
    flags::checkOutputs(
        {{"--record", flags_.record},
         {"--picture", flags_.picture},
         {"--result", flags_.resultPath}},
        {flags_.instance.map, flags_.instance.scen, flags_.params.configPath(), flags_.plan});
    const Params params = flags_.params.resolve();
    const faults::FaultSpec faultSpec = flags_.params.faultSpec();
    // On the wall clock the faults live in the agents' UDP transport, which shm bypasses.
    if (!faultSpec.none() && flags_.clock == "wall" && flags_.process.bus.transport != "udp")
      throw flags::UsageError(
          "--fault with --clock wall acts inside the UDP transport: not with "
          "--transport " +
          flags_.process.bus.transport);
    // The agents apply the faults on receive (in steps, or in their transport on the wall clock);
    // the sim host echoes them into the result.
    std::vector<std::string> faultArgs;
    if (!faultSpec.none()) faultArgs = {"--fault", faults::describe(faultSpec)};
    const io::Instance instance = flags_.instance.load(params);  // bad input fails here, before DDS
    if (!flags_.plan.empty()) {
      // A plan for another instance is refused here too, not after the fleet has started.
      const io::SavedPlan saved{flags_.plan, io::readPlanFile(flags_.plan)};
      io::planInstance(StaticWorld(instance.grid, params), instance, &saved);
    }
    const auto agents = static_cast<int>(instance.scenario.agents.size());
    // Each child's own folder of `corca keys` (docs/security.md), checked before any starts.
    const auto securityOf = [&](const dds::security::Identity& who) {
      std::vector<std::string> args;
      if (flags_.security.empty()) return args;
      const std::string folder = (fs::path(flags_.security) / who.folder()).string();
      try {
        dds::security::checkSecurityFolder(folder);
      } catch (const dds::security::SecurityFileError& e) {
        throw flags::UsageError(std::string("--security: ") + e.what());
      }
      return std::vector<std::string>{"--security", folder};
    };
    securityOf(dds::security::coordinatorIdentity());
    securityOf(dds::security::simHostIdentity());
    for (int first = 0; first < agents; first += flags_.agentsPerProcess)
      securityOf(
          dds::security::agentIdentity(first, std::min(agents - first, flags_.agentsPerProcess)));
    makeLogDir();
    const fs::path config = logs_ / "config.txtpb";
    std::string configText;
    google::protobuf::TextFormat::PrintToString(io::toProto(params), &configText);
    io::writeTextFile(config.string(), configText);

    const std::vector<std::string> bus = dds::processArgs(flags_.process);
    const auto withBus = [&](std::vector<std::string> argv) {
      argv.insert(argv.end(), bus.begin(), bus.end());
      return argv;
    };
    std::vector<std::string> coordinator = {siblingProgram("corca-coordinator"),
                                            "--map",
                                            instance.mapPath,
                                            "--scen",
                                            instance.scenPath,
                                            "--agents",
                                            std::to_string(agents),
                                            "--config",
                                            config.string()};
    if (!flags_.plan.empty()) coordinator.insert(coordinator.end(), {"--plan", flags_.plan});
    const auto coordinatorSecurity = securityOf(dds::security::coordinatorIdentity());
    coordinator.insert(coordinator.end(), coordinatorSecurity.begin(), coordinatorSecurity.end());
    std::vector<std::string> simhost = {siblingProgram("corca-simhost"), "--result",
                                        (logs_ / "result.json").string()};
    const bool wall = flags_.clock == "wall";
    const std::string speed = fmt::format("{:g}", flags_.speed);
    if (flags_.realtime) simhost.insert(simhost.end(), {"--realtime", "--speed", speed});
    const std::vector<std::string> robotArgs = dds::robotArgs(flags_.robot);
    if (wall) {
      simhost.insert(simhost.end(), {"--clock", "wall", "--speed", speed, "--base", flags_.base});
      simhost.insert(simhost.end(), robotArgs.begin(), robotArgs.end());
    }
    std::string recordPath = flags_.record;
    if (recordPath.empty() && !flags_.picture.empty()) recordPath = (logs_ / "run.rec").string();
    if (!recordPath.empty()) {
      simhost.insert(simhost.end(), {"--record", fs::absolute(recordPath).string(),
                                     "--record-every", std::to_string(flags_.recordEvery)});
    }
    if (flags_.tolerateLoss) simhost.push_back("--tolerate-loss");
    simhost.insert(simhost.end(), faultArgs.begin(), faultArgs.end());
    const auto simhostSecurity = securityOf(dds::security::simHostIdentity());
    simhost.insert(simhost.end(), simhostSecurity.begin(), simhostSecurity.end());

    // From here on Ctrl-C stops the children rather than orphaning their DDS state.
    signals_.emplace();
    names_.push_back("corca-coordinator");
    group_.start(withBus(coordinator), (logs_ / "coordinator.out").string(),
                 (logs_ / "coordinator.log").string());
    names_.push_back("corca-simhost");
    const std::size_t simhostIndex = group_.start(
        withBus(simhost), (logs_ / "simhost.out").string(), (logs_ / "simhost.log").string());
    // The sim host times from its own start; what the user waits for starts here.
    const double beforeSimHost = std::chrono::duration<double>(Clock::now() - launched).count();
    const std::string agentProgram = siblingProgram("corca-agent");
    for (int first = 0; first < agents; first += flags_.agentsPerProcess) {
      const int last = std::min(agents, first + flags_.agentsPerProcess) - 1;
      const std::string block = first == last ? std::to_string(first)
                                              : std::to_string(first) + "-" + std::to_string(last);
      names_.push_back("corca-agent " + block);
      std::vector<std::string> argv = {agentProgram};
      if (first == last)
        argv.insert(argv.end(), {"--id", block});
      else
        argv.insert(argv.end(), {"--ids", block});
      if (wall) {
        argv.insert(argv.end(), {"--clock", "wall", "--speed", speed, "--base", flags_.base});
        argv.insert(argv.end(), robotArgs.begin(), robotArgs.end());
      }
      argv.insert(argv.end(), faultArgs.begin(), faultArgs.end());
      const auto agentSecurity = securityOf(dds::security::agentIdentity(first, last - first + 1));
      argv.insert(argv.end(), agentSecurity.begin(), agentSecurity.end());
      group_.start(withBus(argv), (logs_ / ("agent-" + block + ".out")).string(),
                   (logs_ / ("agent-" + block + ".log")).string());
    }
    const std::size_t agentProcesses = names_.size() - 2;

    int failure = 0;
    std::string failureText;
    long peakRssKb = 0;
    double cpuSeconds = 0.0;  // sim host and agents: the load-independent cost of the run
    bool interrupted = false;
    while (group_.running() > 0) {
      if (process::StopSignals::stopped()) {
        // The sim host answers SIGTERM with a result naming the step it stopped at, which the
        // user still gets below.
        group_.stopAll(std::chrono::milliseconds(3000));
        std::fprintf(stderr, "corca: launch interrupted; every process stopped\n");
        interrupted = true;
        break;
      }
      auto exit = group_.waitAny(std::chrono::milliseconds(50));
      if (!exit) continue;
      if (exit->index >= 2) peakRssKb = std::max(peakRssKb, exit->peakRssKb);
      if (exit->index >= 1) cpuSeconds += exit->cpuSeconds;
      // With --tolerate-loss a dead agent is part of the run, which the sim host reports on.
      const bool toleratedLoss = flags_.tolerateLoss && exit->index >= 2;
      if (toleratedLoss && exit->exitCode != 0)
        std::fprintf(stderr, "corca: warning: %s ended (%s); the run goes on without it\n",
                     names_[exit->index].c_str(),
                     exit->signal ? ("signal " + std::to_string(exit->signal)).c_str() : "error");
      if (exit->exitCode != 0 && failure == 0 && !toleratedLoss) {
        failure = exit->exitCode > 0 ? exit->exitCode : kExitRuntime;
        const fs::path log = logs_ / logName(exit->index);
        failureText =
            names_[exit->index] + (exit->signal ? " died of signal " + std::to_string(exit->signal)
                                                : " failed: " + lastLine(log));
      }
      // A lost agent is the sim host's to notice (by its lease) and to name in the result; a
      // failed coordinator or a finished sim host leaves nothing for the others to do.
      const bool coordinatorFailed = exit->index == 0 && exit->exitCode != 0;
      if (exit->index == simhostIndex || coordinatorFailed) {
        std::vector<ChildExit> rest;
        // Agents leave by themselves once they have seen the last tick.
        const auto grace = Clock::now() + std::chrono::seconds(exit->index == simhostIndex ? 3 : 0);
        while (group_.running() > 0 && Clock::now() < grace)
          if (auto e = group_.waitAny(std::chrono::milliseconds(50))) rest.push_back(*e);
        for (const ChildExit& e : group_.stopAll(std::chrono::milliseconds(2000)))
          rest.push_back(e);
        for (const ChildExit& e : rest) {
          if (e.index >= 2) peakRssKb = std::max(peakRssKb, e.peakRssKb);
          cpuSeconds += e.cpuSeconds;
        }
      }
    }
    const fs::path resultFile = logs_ / "result.json";
    if (!fs::exists(resultFile)) {
      std::fprintf(stderr, "corca: error: %s\n",
                   failureText.empty() ? "the sim host wrote no result" : failureText.c_str());
      cleanup();
      if (interrupted) return kExitInterrupted;
      return failure == kExitInvalidInput || failure == kExitUsage ? failure : kExitRuntime;
    }
    proto::RunResult result;
    if (!google::protobuf::util::JsonStringToMessage(readAll(resultFile), &result).ok()) {
      std::fprintf(stderr, "corca: error: cannot read the sim host's result %s\n",
                   resultFile.c_str());
      cleanup();
      return kExitRuntime;
    }
    result.set_agent_peak_rss_mb(static_cast<double>(peakRssKb) / 1024.0);
    result.set_startup_s(result.startup_s() + beforeSimHost);
    result.set_runtime_cpu_s(cpuSeconds);
    const std::string line = io::toJson(result);
    if (!flags_.resultPath.empty()) io::writeTextFile(flags_.resultPath, line + "\n");
    if (flags_.json)
      std::cout << line << std::endl;
    else
      printSummary(result, result.agent_peak_rss_mb(), agentProcesses);
    if (!flags_.picture.empty() && fs::exists(recordPath)) {
      renderRecord(recordPath, flags_.picture, RenderOptions{});
      if (!flags_.json) std::printf("  picture: %s\n", flags_.picture.c_str());
    }
    if (!flags_.record.empty() && !flags_.json)
      std::printf("  record: %s\n", flags_.record.c_str());
    if (!failureText.empty()) std::fprintf(stderr, "corca: error: %s\n", failureText.c_str());
    cleanup();
    if (interrupted) return kExitInterrupted;
    return failure == 0 ? kExitOk : kExitRuntime;
  }

 private:
  std::string logName(std::size_t index) const {
    if (index == 0) return "coordinator.log";
    if (index == 1) return "simhost.log";
    return "agent-" + names_[index].substr(std::string("corca-agent ").size()) + ".log";
  }

  void makeLogDir() {
    if (!flags_.logDir.empty()) {
      logs_ = flags_.logDir;
      fs::create_directories(logs_);
      keepLogs_ = true;
      return;
    }
    std::string pattern = (fs::temp_directory_path() / "corca-launch-XXXXXX").string();
    if (!::mkdtemp(pattern.data())) throw std::runtime_error("cannot create a temporary directory");
    logs_ = pattern;
  }

  void cleanup() {
    // A child killed outright cannot remove its shared-memory segments; Fast DDS's own tool
    // removes those nobody holds any more.
    if (flags_.process.bus.transport == "shm" &&
        std::system("fastdds shm clean >/dev/null 2>&1") != 0)
      std::fprintf(stderr, "corca: warning: 'fastdds shm clean' failed; see /dev/shm\n");
    if (!keepLogs_) {
      std::error_code ignored;
      fs::remove_all(logs_, ignored);
    }
  }

  LaunchFlags flags_;
  ProcessGroup group_;
  std::vector<std::string> names_;
  fs::path logs_;
  bool keepLogs_ = false;
  std::optional<process::StopSignals> signals_;
};

}  // namespace

Command addLaunchCommand(CLI::App& parent) {
  auto flags = std::make_shared<LaunchFlags>();
  Command c;
  c.app = parent.add_subcommand(
      "launch", "Run one instance over DDS: coordinator, sim host and agent processes");
  flags->instance.addTo(*c.app);
  c.app
      ->add_option("--agents-per-process", flags->agentsPerProcess,
                   "Agents hosted by each agent process (1: one process per robot)")
      ->check(flags::kPositiveInteger);
  c.app->add_option("--plan", flags->plan, "Hand out this `corca plan` file instead of planning")
      ->check(CLI::ExistingFile);
  c.app->add_flag("--realtime", flags->realtime, "Pace steps at dt of wall-clock time");
  c.app
      ->add_option("--clock", flags->clock,
                   "lockstep: the sim host steps everyone together; wall: every "
                   "agent runs its own loop on the wall clock against a real-time "
                   "world (docs/realtime.md)")
      ->check(CLI::IsMember({"lockstep", "wall"}));
  c.app
      ->add_option(
          "--base", flags->base,
          "With --clock wall: the robots' base, holonomic or diff-drive (docs/realtime.md)")
      ->check(CLI::IsMember({"holonomic", "diff-drive"}));
  c.app
      ->add_option("--speed", flags->speed,
                   "With --realtime or --clock wall: F times faster than real time")
      ->check(CLI::Range(0.01, 100.0));
  c.app->add_flag("--tolerate-loss", flags->tolerateLoss,
                  "Keep going when an agent process vanishes (its agents become obstacles)");
  c.app->add_flag("--json", flags->json, "Print the result as one JSON line");
  c.app->add_option("--result", flags->resultPath, "Also write the result JSON to this file");
  c.app->add_option("--record", flags->record, "Write the run record here (the sim host's)");
  c.app->add_option("--record-every", flags->recordEvery, "Record one frame every K steps (1)")
      ->check(flags::kPositiveInteger);
  c.app->add_option("--picture", flags->picture, "Draw the run (.png or .svg) from its record");
  c.app->add_option("--logs", flags->logDir,
                    "Keep every process's log in this directory (default: a temporary one, "
                    "removed afterwards)");
  flags->params.addTo(*c.app);
  dds::addRobotFlags(*c.app, flags->robot);
  flags->params.addFaultTo(*c.app);
  dds::addProcessFlags(*c.app, flags->process);
  c.app->add_option("--security", flags->security,
                    "DDS-Security: a `corca keys` folder; each process gets its own subfolder "
                    "(docs/security.md)");
  c.run = [flags] {
    Launch launch(*flags);
    return launch.run();
  };
  return c;
}

}  // namespace corca::cli
