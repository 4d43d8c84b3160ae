#include "io/config_io.h"

#include <google/protobuf/io/tokenizer.h>
#include <google/protobuf/text_format.h>

#include <fstream>
#include <sstream>

#include "common/map/input_error.h"

namespace corca::io {
namespace {

// Keeps the first syntax error with its line, so the message names file and line.
class FirstError : public google::protobuf::io::ErrorCollector {
 public:
  void AddError(int line, google::protobuf::io::ColumnNumber column,
                const std::string& message) override {
    if (line_ >= 0) return;
    line_ = line + 1;
    message_ = "column " + std::to_string(column + 1) + ": " + message;
  }
  int line() const { return line_; }
  const std::string& message() const { return message_; }

 private:
  int line_ = -1;
  std::string message_;
};

}  // namespace

proto::Config toProto(const Params& p) {
  proto::Config c;
  c.set_algo(algorithmName(p.algorithm));
  c.set_radius(p.radius);
  c.set_safety_margin(p.safetyMargin);
  c.set_max_speed(p.maxSpeed);
  c.set_dt(p.dt);
  c.set_observation_range(p.observationRange);
  c.set_max_neighbours(p.maxNeighbours);
  c.set_time_horizon(p.timeHorizon);
  c.set_time_horizon_obst(p.wallHorizon());
  c.set_obstacle_range(p.obstacleRange);
  c.set_goal_tolerance(p.goalTolerance);
  c.set_waypoint_tolerance(p.waypointTolerance);
  c.set_max_steps(static_cast<std::int32_t>(p.maxSteps));
  c.set_stall_window(p.stallWindow);
  c.set_stall_speed(p.stallSpeed);
  c.set_cell_size(p.cellSize);
  c.set_seed(p.seed);
  c.set_corridor_approach(p.corridorApproach);
  c.set_drift_alpha(p.driftAlpha);
  c.set_expansion_reach(p.expansionReach);
  c.set_corridor_batch_limit(p.corridorBatchLimit);
  c.set_mapf_stall_window(p.mapfStallWindow);
  c.set_mapf_stall_speed(p.mapfStallSpeed);
  return c;
}

Params applyConfig(const proto::Config& c, Params p, const std::string& source) {
  if (c.has_algo()) {
    const auto algo = parseAlgorithm(c.algo());
    if (!algo) throw InputError(source, 0, "algo: unknown algorithm '" + c.algo() + "'");
    p.algorithm = *algo;
  }
  if (c.has_radius()) p.radius = c.radius();
  if (c.has_safety_margin()) p.safetyMargin = c.safety_margin();
  if (c.has_max_speed()) p.maxSpeed = c.max_speed();
  if (c.has_dt()) p.dt = c.dt();
  if (c.has_observation_range()) p.observationRange = c.observation_range();
  if (c.has_max_neighbours()) p.maxNeighbours = c.max_neighbours();
  if (c.has_time_horizon()) p.timeHorizon = c.time_horizon();
  if (c.has_time_horizon_obst()) p.timeHorizonObst = c.time_horizon_obst();
  if (c.has_obstacle_range()) p.obstacleRange = c.obstacle_range();
  if (c.has_goal_tolerance()) p.goalTolerance = c.goal_tolerance();
  if (c.has_waypoint_tolerance()) p.waypointTolerance = c.waypoint_tolerance();
  if (c.has_max_steps()) p.maxSteps = c.max_steps();
  if (c.has_stall_window()) p.stallWindow = c.stall_window();
  if (c.has_stall_speed()) p.stallSpeed = c.stall_speed();
  if (c.has_cell_size()) p.cellSize = c.cell_size();
  if (c.has_seed()) p.seed = c.seed();
  if (c.has_corridor_approach()) p.corridorApproach = c.corridor_approach();
  if (c.has_drift_alpha()) p.driftAlpha = c.drift_alpha();
  if (c.has_expansion_reach()) p.expansionReach = c.expansion_reach();
  if (c.has_corridor_batch_limit()) p.corridorBatchLimit = c.corridor_batch_limit();
  if (c.has_mapf_stall_window()) p.mapfStallWindow = c.mapf_stall_window();
  if (c.has_mapf_stall_speed()) p.mapfStallSpeed = c.mapf_stall_speed();
  if (const auto problem = checkParams(p)) throw InputError(source, 0, *problem);
  return p;
}

Params loadConfigFile(const std::string& path, const Params& base) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "cannot read file");
  std::stringstream text;
  text << in.rdbuf();
  proto::Config config;
  google::protobuf::TextFormat::Parser parser;
  FirstError errors;
  parser.RecordErrorsTo(&errors);
  if (!parser.ParseFromString(text.str(), &config)) {
    throw InputError(path, errors.line(), errors.message());
  }
  try {
    return applyConfig(config, base, path);
  } catch (const InputError& e) {
    // Point at the line that set the offending field.
    const std::string field = e.message().substr(0, e.message().find(':'));
    std::istringstream lines(text.str());
    std::string line;
    for (int number = 1; std::getline(lines, line); ++number) {
      const auto start = line.find_first_not_of(" \t");
      if (start == std::string::npos || line.compare(start, field.size(), field) != 0) continue;
      // The whole field name, not a prefix of a longer one (time_horizon vs time_horizon_obst).
      const auto after = line.find_first_not_of(" \t", start + field.size());
      if (after != std::string::npos && (line[after] == ':' || line[after] == '{')) {
        throw InputError(path, number, e.message());
      }
    }
    throw;
  }
}

}  // namespace corca::io
