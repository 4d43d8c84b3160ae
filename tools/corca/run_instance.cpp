#include "tools/corca/run_instance.h"

#include <chrono>
#include <optional>

#include "common/engine/simulation.h"
#include "common/map/input_error.h"
#include "common/map/validate.h"
#include "io/config_io.h"
#include "io/map_files.h"
#include "io/plan_io.h"
#include "io/record_io.h"
#include "io/result_io.h"
#include "tools/corca/command.h"

namespace corca::cli {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

proto::RecordHeader recordHeader(const Instance& instance, const Params& params, int every) {
  proto::RecordHeader h;
  h.set_version(CORCA_VERSION);
  h.set_map(baseName(instance.mapPath));
  h.set_scen(baseName(instance.scenPath));
  h.set_map_width(instance.grid.width());
  h.set_map_height(instance.grid.height());
  std::string blocked(static_cast<std::size_t>(instance.grid.cellCount()), '\0');
  for (int i = 0; i < instance.grid.cellCount(); ++i)
    blocked[static_cast<std::size_t>(i)] = instance.grid.blocked(instance.grid.cellOf(i)) ? 1 : 0;
  h.set_blocked(blocked);
  h.set_cell_size(instance.grid.cellSize());
  *h.mutable_config() = io::toProto(params);
  for (const AgentTask& t : instance.scenario.agents) {
    h.add_starts(static_cast<float>(t.start.x()));
    h.add_starts(static_cast<float>(t.start.y()));
    h.add_goals(static_cast<float>(t.goal.x()));
    h.add_goals(static_cast<float>(t.goal.y()));
  }
  h.set_agents(static_cast<std::int32_t>(instance.scenario.agents.size()));
  h.set_algo(algorithmName(params.algorithm));
  h.set_every(every);
  return h;
}

// Encodes frames with waypoints and tokens only for the agents whose values changed.
class FrameEncoder {
 public:
  proto::RecordFrame encode(const Simulation& sim) {
    proto::RecordFrame f;
    f.set_step(sim.steps());
    std::string modes;
    std::string tokenStatus;
    std::string tokenDirection;
    last_.resize(sim.agentCount());
    for (std::size_t i = 0; i < sim.agentCount(); ++i) {
      f.add_positions(static_cast<float>(sim.positions()[i].x()));
      f.add_positions(static_cast<float>(sim.positions()[i].y()));
      const Decision& d = sim.lastDecisions()[i];
      modes.push_back(static_cast<char>(sim.monitor().atGoal()[i] ? AgentMode::kParked : d.mode));
      const Snapshot now{static_cast<float>(d.waypoint.x()),
                         static_cast<float>(d.waypoint.y()),
                         d.token ? d.token->corridor : -1,
                         d.token ? d.token->claimStep : 0,
                         d.token ? 1 + static_cast<int>(d.token->status) : 0,
                         d.token ? d.token->direction : 0};
      if (first_ || !(now == last_[i])) {
        f.add_changed(static_cast<std::int32_t>(i));
        f.add_waypoints(now.x);
        f.add_waypoints(now.y);
        f.add_token_corridor(now.corridor);
        f.add_token_claim_step(now.claimStep);
        tokenStatus.push_back(static_cast<char>(now.status));
        tokenDirection.push_back(static_cast<char>(now.direction));
        last_[i] = now;
      }
    }
    first_ = false;
    f.set_modes(modes);
    f.set_token_status(tokenStatus);
    f.set_token_direction(tokenDirection);
    if (sim.agentCount() > 0 && sim.agents().front().fallback()) {
      std::string phases;
      for (std::size_t i = 0; i < sim.agentCount(); ++i) {
        const FallbackController& fb = *sim.agents()[i].fallback();
        phases.push_back(static_cast<char>(fb.phase()));
        f.add_fallback_group(fb.group());
      }
      f.set_fallback_phase(phases);
    }
    return f;
  }

 private:
  struct Snapshot {
    float x = 0, y = 0;
    int corridor = -1;
    std::int64_t claimStep = 0;
    int status = 0;
    int direction = 0;
    bool operator==(const Snapshot&) const = default;
  };
  std::vector<Snapshot> last_;
  bool first_ = true;
};

// Wall clock around every -MAPF solve: the core itself never reads a clock.
class SolveTimer : public SolveObserver {
 public:
  void solveStarted(std::size_t) override { start_ = Clock::now(); }
  void solveFinished(std::size_t) override { seconds_ += secondsSince(start_); }
  double seconds() const { return seconds_; }

 private:
  Clock::time_point start_;
  double seconds_ = 0.0;
};

}  // namespace

std::string baseName(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

Instance loadInstance(const std::string& mapPath, const std::string& scenPath, int agents,
                      const Params& params) {
  Instance instance;
  instance.mapPath = mapPath;
  instance.scenPath = scenPath;
  instance.grid = io::loadMapFile(mapPath, params.cellSize);
  instance.scenario = takeFirstAgents(io::loadScenarioFile(scenPath, params.cellSize), agents);
  validateInstance(instance.grid, instance.scenario, params.radius, baseName(mapPath));
  return instance;
}

void InstanceFlags::addTo(CLI::App& app) {
  app.add_option("--map", map, "MovingAI .map file")->required()->check(CLI::ExistingFile);
  app.add_option("--scen", scen, "MovingAI .scen or corca .scenario file")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--agents", agents, "Number of agents: the first N of the scenario")
      ->required()
      ->check(kPositiveInteger);
}

FleetPlan planInstance(const StaticWorld& world, const Instance& instance, const SavedPlan* saved) {
  if (!saved) return preprocess(world, instance.scenario.agents);
  const char* algo = algorithmName(world.params.algorithm);
  if (saved->file.config().algo() != algo) {
    throw InputError(saved->path, 0,
                     "plan was made for --algo " + saved->file.config().algo() + ", not " + algo);
  }
  return io::fromPlanFile(saved->file, saved->path, instance.grid, instance.scenario.agents,
                          baseName(instance.mapPath));
}

proto::RunResult runInProcess(const Instance& instance, const Params& params,
                              const RunOptions& options) {
  const auto planStart = Clock::now();
  auto world = std::make_shared<const StaticWorld>(instance.grid, params);
  const FleetPlan plan = planInstance(*world, instance, options.plan ? &*options.plan : nullptr);
  Simulation sim(world, instance.scenario.agents, plan);
  const double planSeconds = secondsSince(planStart);
  SolveTimer solveTimer;
  sim.setSolveObserver(&solveTimer);

  std::optional<io::RecordWriter> record;
  FrameEncoder encoder;
  if (!options.recordPath.empty()) {
    record.emplace(options.recordPath, recordHeader(instance, params, options.recordEvery));
    record->write(encoder.encode(sim));
  }

  double wall = 0.0;
  double stepMax = 0.0;
  while (!sim.finished()) {
    const auto stepStart = Clock::now();
    sim.step();
    const double seconds = secondsSince(stepStart);
    wall += seconds;
    stepMax = std::max(stepMax, seconds);
    if (record && (sim.steps() % options.recordEvery == 0 || sim.finished()))
      record->write(encoder.encode(sim));
  }

  proto::RunResult result =
      io::makeResult({baseName(instance.mapPath), baseName(instance.scenPath), "inprocess"}, params,
                     sim.monitor());
  result.set_plan_s(planSeconds);
  if (plan.guidance.used) {
    *result.mutable_guidance() = io::toProto(plan.guidance);
  }
  result.set_wall_s(wall);
  result.set_step_ms_mean(sim.steps() > 0 ? 1e3 * wall / static_cast<double>(sim.steps()) : 0.0);
  result.set_step_ms_max(1e3 * stepMax);
  if (behaviourOf(params.algorithm).fallback) {
    const FallbackStats fb = sim.fallbackStats();
    result.set_mapf_calls(static_cast<std::int32_t>(fb.calls));
    result.set_mapf_agents(static_cast<std::int32_t>(fb.agents));
    result.set_mapf_solve_ms(1e3 * solveTimer.seconds());
    result.set_mapf_failed(static_cast<std::int32_t>(fb.failed));
  }
  return result;
}

}  // namespace corca::cli
