#include "io/instance.h"

#include <sstream>

#include "common/map/input_error.h"
#include "common/map/validate.h"
#include "common/plan/agent_body.h"
#include "io/map_files.h"
#include "io/plan_io.h"

namespace corca::io {

void checkBodies(const Scenario& scenario, const Params& params) {
  for (std::size_t i = 0; i < scenario.agents.size(); ++i) {
    const AgentTask& task = scenario.agents[i];
    if (!task.radius && !task.maxSpeed) continue;  // the parameters', checked with them
    if (auto problem = checkBody(bodyOf(task, params), params))
      throw InputError(scenario.source, task.sourceLine,
                       "agent " + std::to_string(i) + ": " + *problem);
  }
}

std::string baseName(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

Instance loadInstance(const std::string& mapPath, const std::string& scenPath, int agents,
                      const Params& params) {
  Instance instance;
  instance.mapPath = mapPath;
  instance.scenPath = scenPath;
  instance.grid = loadMapFile(mapPath, params.cellSize);
  instance.scenario = takeFirstAgents(loadScenarioFile(scenPath, params.cellSize), agents);
  checkBodies(instance.scenario, params);
  validateInstance(instance.grid, instance.scenario, params.radius, baseName(mapPath));
  return instance;
}

FleetPlan planInstance(const StaticWorld& world, const Instance& instance, const SavedPlan* saved) {
  if (!saved) return preprocess(world, instance.scenario.agents);
  const char* algo = algorithmName(world.params.algorithm);
  if (saved->file.config().algo() != algo) {
    throw InputError(saved->path, 0,
                     "plan was made for --algo " + saved->file.config().algo() + ", not " + algo);
  }
  // The plan is authoritative for the bodies: a run told another default radius or speed would
  // judge contacts, or move its robots, otherwise than the plan's processes.
  const proto::Config& planned = saved->file.config();
  const auto disagree = [&](const char* flag, bool has, double plan, double run) {
    if (has && plan != run) {
      std::ostringstream why;
      why << "plan was made with --" << flag << " " << plan << ", not " << run
          << " (the plan is authoritative: leave the flag out or plan again)";
      throw InputError(saved->path, 0, why.str());
    }
  };
  disagree("radius", planned.has_radius(), planned.radius(), world.params.radius);
  disagree("max-speed", planned.has_max_speed(), planned.max_speed(), world.params.maxSpeed);
  return fromPlanFile(saved->file, saved->path, instance.grid, instance.scenario.agents,
                      baseName(instance.mapPath));
}

}  // namespace corca::io
