#include "io/instance.h"

#include "common/map/input_error.h"
#include "common/map/validate.h"
#include "io/map_files.h"
#include "io/plan_io.h"

namespace corca::io {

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
  return fromPlanFile(saved->file, saved->path, instance.grid, instance.scenario.agents,
                      baseName(instance.mapPath));
}

}  // namespace corca::io
