// One instance from files, and its plan: what `corca run`, `corca launch` and the coordinator all
// start from, so that they load, validate and plan an instance in exactly the same way.
#pragma once

#include <string>

#include "common/config/params.h"
#include "common/map/grid.h"
#include "common/map/scenario.h"
#include "common/plan/fleet_plan.h"
#include "common/world/static_world.h"
#include "io/proto/plan.pb.h"

namespace corca::io {

struct Instance {
  std::string mapPath;
  std::string scenPath;
  Grid grid;
  Scenario scenario;  // the first k agents, validated
};

// Throws InputError for any problem with the files (see common/map/validate.h).
Instance loadInstance(const std::string& mapPath, const std::string& scenPath, int agents,
                      const Params& params);

// The scenario's own bodies (corca's format: per-agent radius and max_speed): throws InputError
// naming the scenario file, the agent's line and the agent for one checkBody refuses
// (common/plan/agent_body.h). loadInstance calls it.
void checkBodies(const Scenario& scenario, const Params& params);

// A `corca plan` file, read once.
struct SavedPlan {
  std::string path;
  proto::PlanFile file;
};

// Pre-processing for the instance (Algorithm 2), or `saved` after checking it fits.
FleetPlan planInstance(const StaticWorld& world, const Instance& instance, const SavedPlan* saved);

// The file name of a path: what results and records call a map or scenario.
std::string baseName(const std::string& path);

}  // namespace corca::io
