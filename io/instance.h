// Loads an instance from files, plans it, runs it in-process with a wall clock around each step,
// optionally records it, and returns the RunResult.
#pragma once

#include <CLI/CLI.hpp>
#include <memory>
#include <optional>
#include <string>

#include "common/config/params.h"
#include "common/map/grid.h"
#include "common/map/scenario.h"
#include "common/plan/fleet_plan.h"
#include "io/proto/plan.pb.h"
#include "io/proto/result.pb.h"

namespace corca::cli {

struct Instance {
  std::string mapPath;
  std::string scenPath;
  Grid grid;
  Scenario scenario;  // the first k agents, validated
};

// Throws InputError for any problem with the files (see common/map/validate.h).
Instance loadInstance(const std::string& mapPath, const std::string& scenPath, int agents,
                      const Params& params);

// The --map, --scen and --agents flags of the commands that work on one instance.
struct InstanceFlags {
  std::string map;
  std::string scen;
  int agents = 0;
  void addTo(CLI::App& app);
  Instance load(const Params& params) const { return loadInstance(map, scen, agents, params); }
};

// A `corca plan` file, read once.
struct SavedPlan {
  std::string path;
  proto::PlanFile file;
};

struct RunOptions {
  std::string recordPath;  // empty: no record
  int recordEvery = 1;
  std::optional<SavedPlan> plan;  // none: plan now
};

// Pre-processing for the instance (Algorithm 2), or `saved` after checking it fits.
FleetPlan planInstance(const StaticWorld& world, const Instance& instance, const SavedPlan* saved);

proto::RunResult runInProcess(const Instance& instance, const Params& params,
                              const RunOptions& options);

std::string baseName(const std::string& path);

}  // namespace corca::cli
