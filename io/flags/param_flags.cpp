#include "io/flags/param_flags.h"

#include <algorithm>
#include <limits>

#include "common/map/input_error.h"
#include "io/config_io.h"
#include "tools/corca/command.h"

namespace corca::cli {

void ParamFlags::addTo(CLI::App& app) {
  app.add_option("--config", configPath_,
                 "Config file (corca.proto.Config in Protobuf text format)")
      ->check(CLI::ExistingFile);
  app.add_option("--algo", algo_, "orca, orca-mapf, corca, corca-mapf, lns-orca, corca-nodrift");
  app.add_option("--radius", radius_, "True agent radius, m (0.3)");
  app.add_option("--safety-margin", safetyMargin_, "Added to the radius for velocities, m (0.1)");
  app.add_option("--max-speed", maxSpeed_, "Maximum speed, m/s (1)");
  app.add_option("--dt", dt_, "Step length, s (0.1)");
  app.add_option("--observation-range", observationRange_, "Neighbours seen within, m (3)");
  app.add_option("--max-neighbours", maxNeighbours_, "Nearest neighbours considered (10)");
  app.add_option("--time-horizon", timeHorizon_, "Agent-agent ORCA horizon, s (5.4)");
  app.add_option("--time-horizon-obst", timeHorizonObst_,
                 "Agent-obstacle ORCA horizon, s (orca, orca-mapf: 33; the others: 5)");
  app.add_option("--obstacle-range", obstacleRange_, "Obstacle segments considered within, m (1)");
  app.add_option("--goal-tolerance", goalTolerance_, "Parked when this close to the goal, m (0.1)");
  app.add_option("--waypoint-tolerance", waypointTolerance_, "Waypoint reached within, m (0.3)");
  app.add_option("--max-steps", maxSteps_, "Step limit (30000)");
  app.add_option("--stall-window", stallWindow_, "Stall detection window, steps (1000)");
  app.add_option("--stall-speed", stallSpeed_, "Stalled below this mean speed, m/s (1e-4)");
  app.add_option("--cell-size", cellSize_, "Metres per grid cell (1)");
  app.add_option("--seed", seed_, "Seed for everything random (1)");
  app.add_option("--corridor-approach", corridorApproach_,
                 "Claim a corridor this close to it, m (1.5)");
  app.add_option("--drift-alpha", driftAlpha_, "Drift speed factor back to the drift origin (0.5)");
  app.add_option("--expansion-reach", expansionReach_,
                 "Near a waiting agent counts as approaching, m (1)");
  app.add_option("--corridor-batch-limit", corridorBatchLimit_,
                 "Longest wait, s, of an opposite claim while a stream keeps joining (10)");
  app.add_option("--mapf-stall-window", mapfStallWindow_,
                 "-MAPF: steps of low mean speed that trigger the fallback (250)");
  app.add_option("--mapf-stall-speed", mapfStallSpeed_,
                 "-MAPF: mean speed, m/s, below which an agent counts as stalled (0.1)");
}

Params ParamFlags::resolve() const {
  Params p;
  if (!configPath_.empty()) p = io::loadConfigFile(configPath_, p);
  proto::Config flags;
  if (algo_) flags.set_algo(*algo_);
  if (radius_) flags.set_radius(*radius_);
  if (safetyMargin_) flags.set_safety_margin(*safetyMargin_);
  if (maxSpeed_) flags.set_max_speed(*maxSpeed_);
  if (dt_) flags.set_dt(*dt_);
  if (observationRange_) flags.set_observation_range(*observationRange_);
  if (maxNeighbours_) flags.set_max_neighbours(*maxNeighbours_);
  if (timeHorizon_) flags.set_time_horizon(*timeHorizon_);
  if (timeHorizonObst_) flags.set_time_horizon_obst(*timeHorizonObst_);
  if (obstacleRange_) flags.set_obstacle_range(*obstacleRange_);
  if (goalTolerance_) flags.set_goal_tolerance(*goalTolerance_);
  if (waypointTolerance_) flags.set_waypoint_tolerance(*waypointTolerance_);
  if (maxSteps_) {
    if (*maxSteps_ > std::numeric_limits<std::int32_t>::max()) {
      throw UsageError("--max-steps: at most " +
                       std::to_string(std::numeric_limits<std::int32_t>::max()));
    }
    flags.set_max_steps(static_cast<std::int32_t>(*maxSteps_));
  }
  if (stallWindow_) flags.set_stall_window(*stallWindow_);
  if (stallSpeed_) flags.set_stall_speed(*stallSpeed_);
  if (cellSize_) flags.set_cell_size(*cellSize_);
  if (seed_) flags.set_seed(*seed_);
  if (corridorApproach_) flags.set_corridor_approach(*corridorApproach_);
  if (driftAlpha_) flags.set_drift_alpha(*driftAlpha_);
  if (expansionReach_) flags.set_expansion_reach(*expansionReach_);
  if (corridorBatchLimit_) flags.set_corridor_batch_limit(*corridorBatchLimit_);
  if (mapfStallWindow_) flags.set_mapf_stall_window(*mapfStallWindow_);
  if (mapfStallSpeed_) flags.set_mapf_stall_speed(*mapfStallSpeed_);
  try {
    p = io::applyConfig(flags, p, "command line");
  } catch (const InputError& e) {
    // A bad flag value is a usage error; name the flag, not the config field.
    std::string field = e.message().substr(0, e.message().find(':'));
    std::replace(field.begin(), field.end(), '_', '-');
    throw UsageError("--" + field + e.message().substr(field.size()));
  }
  return p;
}

}  // namespace corca::cli
