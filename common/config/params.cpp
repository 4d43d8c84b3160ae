#include "common/config/params.h"

#include <array>
#include <cmath>
#include <utility>

namespace corca {
namespace {

constexpr std::array<std::pair<Algorithm, const char*>, 6> kAlgorithmNames = {{
    {Algorithm::kOrca, "orca"},
    {Algorithm::kOrcaMapf, "orca-mapf"},
    {Algorithm::kCorca, "corca"},
    {Algorithm::kCorcaMapf, "corca-mapf"},
    {Algorithm::kLnsOrca, "lns-orca"},
    {Algorithm::kCorcaNoDrift, "corca-nodrift"},
}};

bool positiveFinite(double v) {
  return std::isfinite(v) && v > 0.0;
}

}  // namespace

const char* algorithmName(Algorithm a) {
  for (const auto& [algo, name] : kAlgorithmNames)
    if (algo == a) return name;
  return "unknown";
}

std::optional<Algorithm> parseAlgorithm(const std::string& name) {
  for (const auto& [algo, n] : kAlgorithmNames)
    if (name == n) return algo;
  return std::nullopt;
}

double defaultWallHorizon(Algorithm a) {
  constexpr double kBaselineWallHorizon = 33.0;
  constexpr double kGuidedWallHorizon = 5.0;
  return a == Algorithm::kOrca || a == Algorithm::kOrcaMapf ? kBaselineWallHorizon
                                                            : kGuidedWallHorizon;
}

std::optional<std::string> checkParams(const Params& p) {
  if (!positiveFinite(p.radius)) return "radius: must be a positive number";
  if (!(std::isfinite(p.safetyMargin) && p.safetyMargin >= 0.0))
    return "safety_margin: must be zero or positive";
  if (!positiveFinite(p.maxSpeed)) return "max_speed: must be a positive number";
  if (!positiveFinite(p.dt)) return "dt: must be a positive number";
  if (!positiveFinite(p.observationRange)) return "observation_range: must be a positive number";
  if (p.maxNeighbours < 0) return "max_neighbours: must be zero or positive";
  if (!positiveFinite(p.timeHorizon)) return "time_horizon: must be a positive number";
  if (!positiveFinite(p.wallHorizon())) return "time_horizon_obst: must be a positive number";
  if (!positiveFinite(p.obstacleRange)) return "obstacle_range: must be a positive number";
  if (!positiveFinite(p.goalTolerance)) return "goal_tolerance: must be a positive number";
  if (!positiveFinite(p.waypointTolerance)) return "waypoint_tolerance: must be a positive number";
  if (!(std::isfinite(p.corridorApproach) && p.corridorApproach >= 0.0))
    return "corridor_approach: must be zero or positive";
  if (!(std::isfinite(p.driftAlpha) && p.driftAlpha > 0.0 && p.driftAlpha < 1.0))
    return "drift_alpha: must be in (0, 1)";
  if (!(std::isfinite(p.expansionReach) && p.expansionReach >= 0.0))
    return "expansion_reach: must be zero or positive";
  if (!(std::isfinite(p.corridorBatchLimit) && p.corridorBatchLimit >= 0.0))
    return "corridor_batch_limit: must be zero or positive";
  if (p.mapfStallWindow <= 0) return "mapf_stall_window: must be positive";
  if (!(std::isfinite(p.mapfStallSpeed) && p.mapfStallSpeed >= 0.0))
    return "mapf_stall_speed: must be zero or positive";
  if (p.maxSteps <= 0) return "max_steps: must be positive";
  if (p.stallWindow <= 0) return "stall_window: must be positive";
  if (!(std::isfinite(p.stallSpeed) && p.stallSpeed >= 0.0))
    return "stall_speed: must be zero or positive";
  if (!positiveFinite(p.cellSize)) return "cell_size: must be a positive number";
  if (2.0 * p.velocityRadius() >= p.cellSize)
    return "safety_margin: radius plus safety margin must be below half the cell size, or one-cell "
           "passages close";
  return std::nullopt;
}

}  // namespace corca
