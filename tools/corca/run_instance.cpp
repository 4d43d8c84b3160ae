#include "tools/corca/run_instance.h"

#include <time.h>

#include <chrono>
#include <optional>
#include <set>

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

// CPU time of the calling thread: what a step cost, whatever else shares the core.
double threadCpuSeconds() {
  timespec t{};
  ::clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

proto::RecordHeader recordHeader(const Instance& instance, const Params& params, int every,
                                 const StaticWorld& world, const FleetPlan& plan) {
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
  // What the replay viewer draws on demand: plans and corridors are fixed for the run, so they
  // go in the header once rather than in frames.
  const Grid& grid = instance.grid;
  for (const AgentPlan& agent : plan.agents) {
    proto::AgentRoute* route = h.add_routes();
    for (const Cell& c : agent.guidance) route->add_guidance(grid.index(c));
    for (const Vec2& w : agent.waypoints) {
      route->add_waypoints(static_cast<float>(w.x()));
      route->add_waypoints(static_cast<float>(w.y()));
    }
  }
  for (const Corridor& corridor : world.corridors.corridors()) {
    proto::CellList* cells = h.add_corridors();
    for (const Cell& c : corridor.cells) cells->add_cells(grid.index(c));
  }
  return h;
}

// Encodes frames with waypoints and tokens only for the agents whose values changed.
class FrameEncoder {
 public:
  // Called after every step, recorded or not, so that a contact between two recorded frames
  // still shows in the next one.
  void noteContacts(const Simulation& sim) {
    for (const int i : sim.monitor().agentsInContact()) contacts_.insert(i);
  }

  proto::RecordFrame encode(const Simulation& sim) {
    proto::RecordFrame f;
    f.set_step(sim.steps());
    for (const int i : contacts_) f.add_contacts(i);
    contacts_.clear();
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
  std::set<int> contacts_;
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

  std::optional<io::RecordWriter> record;
  FrameEncoder encoder;
  if (!options.recordPath.empty()) {
    record.emplace(options.recordPath,
                   recordHeader(instance, params, options.recordEvery, *world, plan));
    record->write(encoder.encode(sim));
  }

  double wall = 0.0;
  double cpu = 0.0;
  double stepMax = 0.0;
  while (!sim.finished()) {
    const auto stepStart = Clock::now();
    const double cpuStart = threadCpuSeconds();
    sim.step();
    cpu += threadCpuSeconds() - cpuStart;
    const double seconds = secondsSince(stepStart);
    wall += seconds;
    stepMax = std::max(stepMax, seconds);
    if (record) encoder.noteContacts(sim);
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
  result.set_step_cpu_ms_mean(sim.steps() > 0 ? 1e3 * cpu / static_cast<double>(sim.steps()) : 0.0);
  return result;
}

}  // namespace corca::cli
