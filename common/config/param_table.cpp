#include "common/config/param_table.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <type_traits>

namespace corca {
namespace {

double defaultWallHorizonOf(const Params& p) {
  return defaultWallHorizon(p.algorithm);
}

using R = ParamRange;

// In the order of Params, which is the order checkParams reports the first violation in.
const std::array<ParamInfo, 24> kParams = {{
    {"algo", &Params::algorithm, R::kAlgorithm, "", "the algorithm"},
    {"radius", &Params::radius, R::kPositive, "m",
     "true agent radius: collisions are judged with it"},
    {"safety_margin", &Params::safetyMargin, R::kNonNegative, "m",
     "added to the radius when velocities are computed"},
    {"max_speed", &Params::maxSpeed, R::kPositive, "m/s",
     "maximum speed; at most 100, faster than any robot, so that a step stays under 1 km", nullptr,
     100.0},
    {"dt", &Params::dt, R::kPositive, "s",
     "step length; at most 10, so that a step at max_speed stays under 1 km, and at least 1e-06, "
     "so that every duration is a countable number of steps",
     nullptr, 10.0, 1e-6},
    {"observation_range", &Params::observationRange, R::kPositive, "m",
     "neighbours farther than this are not seen; at most 10000, beyond any map's extent", nullptr,
     1e4},
    {"max_neighbours", &Params::maxNeighbours, R::kNonNegative, "",
     "nearest neighbours considered; at most 10000, more than an agent can ever see", nullptr, 1e4},
    {"time_horizon", &Params::timeHorizon, R::kPositive, "s",
     "agent-agent ORCA horizon; at most 10000, past which the constraints no longer change",
     nullptr, 1e4},
    {"time_horizon_obst", &Params::timeHorizonObst, R::kPositive, "s",
     "agent-obstacle ORCA horizon; unset: 33 s for orca and orca-mapf (the public baseline's), "
     "5 s for the others; at most 10000",
     defaultWallHorizonOf, 1e4},
    {"obstacle_range", &Params::obstacleRange, R::kPositive, "m",
     "obstacle segments farther than this are ignored; at most 10000, beyond any map's extent",
     nullptr, 1e4},
    {"goal_tolerance", &Params::goalTolerance, R::kPositive, "m",
     "an agent this close to its goal is parked there; at most half the cell size, or an agent "
     "in the next cell would count as arrived"},
    {"waypoint_tolerance", &Params::waypointTolerance, R::kPositive, "m",
     "an intermediate waypoint this close is reached; at most 10000, beyond any map's extent",
     nullptr, 1e4},
    {"corridor_approach", &Params::corridorApproach, R::kNonNegative, "m",
     "claim a corridor this close to its first cell's centre (C-ORCA*); at most 10000", nullptr,
     1e4},
    {"drift_alpha", &Params::driftAlpha, R::kOpenUnit, "",
     "drift speed factor back to the drift origin (C-ORCA*)"},
    {"expansion_reach", &Params::expansionReach, R::kNonNegative, "m",
     "near a waiting agent counts as approaching its corridor (C-ORCA*); at most 10000", nullptr,
     1e4},
    {"corridor_batch_limit", &Params::corridorBatchLimit, R::kNonNegative, "s",
     "longest wait of an opposite claim while its corridor's stream keeps joining (C-ORCA*); at "
     "most 1e6, so that it stays a whole number of steps",
     nullptr, 1e6},
    {"mapf_stall_window", &Params::mapfStallWindow, R::kPositive, "steps",
     "steps of low mean speed after which an agent may start a fallback (-MAPF); at most 100000: "
     "every agent keeps one speed per step of it",
     nullptr, 1e5},
    {"mapf_stall_speed", &Params::mapfStallSpeed, R::kNonNegative, "m/s",
     "an agent whose mean speed over that window is below this is stalled (-MAPF); at most 100",
     nullptr, 100.0},
    {"max_steps", &Params::maxSteps, R::kPositive, "steps",
     "step limit: the run ends unsolved (stop_reason \"max_steps\")"},
    {"stall_window", &Params::stallWindow, R::kPositive, "steps",
     "steps over which the fleet's mean speed is measured"},
    {"stall_speed", &Params::stallSpeed, R::kNonNegative, "m/s",
     "the run ends stalled (stop_reason \"stalled\") below this mean speed; at most 100", nullptr,
     100.0},
    {"cell_size", &Params::cellSize, R::kPositive, "m",
     "metres per grid cell; at most 100, so that positions on the largest maps stay far from "
     "the range of a cell index",
     nullptr, 100.0},
    {"seed", &Params::seed, R::kAny, "", "seed for everything random"},
    {"token_protocol", &Params::tokenProtocol, R::kTokenProtocol, "",
     "corridor tokens; unset: step in lock-step runs, handshake on the wall clock"},
}};

std::string numberText(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", v);
  return buffer;
}

// A number's range; nullopt when it is inside. Every member type converts to double with its
// sign and its place against 0 and 1 intact.
std::optional<std::string> outside(double v, bool real, ParamRange range, double max, double min) {
  const bool finite = std::isfinite(v);
  if (finite && v > max && range != R::kAny && range != R::kAlgorithm)
    return "must be at most " + numberText(max);
  if (finite && v > 0.0 && v < min) return "must be at least " + numberText(min);
  switch (range) {
    case R::kPositive:
      if (finite && v > 0.0) return std::nullopt;
      return real ? "must be a positive number" : "must be positive";
    case R::kNonNegative:
      if (finite && v >= 0.0) return std::nullopt;
      return "must be zero or positive";
    case R::kOpenUnit:
      if (finite && v > 0.0 && v < 1.0) return std::nullopt;
      return "must be in (0, 1)";
    case R::kAny:
    case R::kAlgorithm:
    case R::kTokenProtocol:
      return std::nullopt;
  }
  return std::nullopt;
}

}  // namespace

std::span<const ParamInfo> paramTable() {
  return kParams;
}

std::string flagName(const ParamInfo& info) {
  std::string flag = std::string("--") + info.name;
  for (char& c : flag)
    if (c == '_') c = '-';
  return flag;
}

std::string rangeText(const ParamInfo& info) {
  if (std::isfinite(info.max)) {
    if (std::isfinite(info.min))
      return "in [" + numberText(info.min) + ", " + numberText(info.max) + "]";
    if (info.range == R::kPositive) return "in (0, " + numberText(info.max) + "]";
    if (info.range == R::kNonNegative) return "in [0, " + numberText(info.max) + "]";
  }
  switch (info.range) {
    case R::kAny:
      return "any";
    case R::kPositive:
      return "positive";
    case R::kNonNegative:
      return "zero or positive";
    case R::kOpenUnit:
      return "in (0, 1)";
    case R::kAlgorithm:
      return algorithmNames();
    case R::kTokenProtocol:
      return tokenProtocolNames();
  }
  return "any";
}

std::string valueText(const Params& p, const ParamInfo& info) {
  return std::visit(
      [&](auto member) -> std::string {
        const auto& v = p.*member;
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, Algorithm>) {
          return algorithmName(v);
        } else if constexpr (std::is_same_v<T, std::optional<TokenProtocol>>) {
          return v ? tokenProtocolName(*v) : "unset";
        } else if constexpr (std::is_same_v<T, std::optional<double>>) {
          return v ? numberText(*v) : "unset";
        } else if constexpr (std::is_floating_point_v<T>) {
          return numberText(v);
        } else {
          return std::to_string(v);
        }
      },
      info.member);
}

std::optional<std::string> checkParam(const Params& p, const ParamInfo& info) {
  const std::optional<std::string> reason = std::visit(
      [&](auto member) -> std::optional<std::string> {
        const auto& v = p.*member;
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, Algorithm>) {
          return std::nullopt;  // the enum holds only valid names
        } else if constexpr (std::is_same_v<T, std::optional<TokenProtocol>>) {
          return std::nullopt;  // likewise
        } else if constexpr (std::is_same_v<T, std::optional<double>>) {
          return outside(v ? *v : info.unset(p), true, info.range, info.max, info.min);
        } else {
          return outside(static_cast<double>(v), std::is_floating_point_v<T>, info.range, info.max,
                         info.min);
        }
      },
      info.member);
  if (!reason) return std::nullopt;
  return std::string(info.name) + ": " + *reason;
}

}  // namespace corca
