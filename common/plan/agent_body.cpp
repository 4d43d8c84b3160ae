// Per-agent bodies (issue 21 item 3): resolving a scenario's values against the run's parameters
// and the rules a body must keep.
#include "common/plan/agent_body.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "common/config/behaviour.h"

namespace corca {
namespace {

// The speed range max_speed has as a parameter (param_table.cpp): a step stays under 1 km.
constexpr double kFastestBody = 100.0;
// The -MAPF fallback's group deadline allows 30 steps per plan move (kFallbackStepsPerMove,
// fallback_solver.h), for a robot that crosses a cell in 10 and waits now and then. A slower
// robot must still cross a cell in 20 steps, or its groups would dissolve before it arrives.
constexpr double kFallbackStepsPerCell = 20.0;

std::string number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace

AgentBody bodyOf(const AgentTask& task, const Params& params) {
  return AgentBody{task.radius.value_or(params.radius), task.maxSpeed.value_or(params.maxSpeed)};
}

std::vector<AgentBody> bodiesOf(const std::vector<AgentTask>& tasks, const Params& params) {
  std::vector<AgentBody> bodies;
  bodies.reserve(tasks.size());
  for (const AgentTask& t : tasks) bodies.push_back(bodyOf(t, params));
  return bodies;
}

AgentBody bodyAt(std::span<const AgentBody> bodies, std::size_t id, const Params& params) {
  return id < bodies.size() ? bodies[id] : AgentBody{params.radius, params.maxSpeed};
}

bool uniformBodies(std::span<const AgentBody> bodies, const Params& params) {
  return std::all_of(bodies.begin(), bodies.end(), [&](const AgentBody& b) {
    return b.radius == params.radius && b.maxSpeed == params.maxSpeed;
  });
}

Params paramsFor(const Params& params, const AgentBody& body) {
  Params own = params;
  own.radius = body.radius;
  own.maxSpeed = body.maxSpeed;
  return own;
}

double fastestSpeed(std::span<const AgentBody> bodies, const Params& params) {
  double fastest = params.maxSpeed;
  for (const AgentBody& b : bodies) fastest = std::max(fastest, b.maxSpeed);
  return fastest;
}

std::vector<double> radiiOf(std::span<const AgentBody> bodies) {
  std::vector<double> radii;
  radii.reserve(bodies.size());
  for (const AgentBody& b : bodies) radii.push_back(b.radius);
  return radii;
}

std::optional<std::string> checkBody(const AgentBody& body, const Params& params,
                                     double trackingError) {
  // Written as !(good) so that NaN, which compares false with everything, is refused too.
  if (!(body.radius > 0.0) || !std::isfinite(body.radius))
    return "radius: must be a positive number, got " + number(body.radius);
  if (!(body.maxSpeed > 0.0) || !(body.maxSpeed <= kFastestBody))
    return "max_speed: must be a positive number, at most " + number(kFastestBody) + ", got " +
           number(body.maxSpeed);
  // A body never faster than the stall speeds would count as stalled while it moves.
  if (!(body.maxSpeed > params.stallSpeed))
    return "max_speed: " + number(body.maxSpeed) + " must be above stall_speed " +
           number(params.stallSpeed);
  if (behaviourOf(params.algorithm).fallback && !(body.maxSpeed > params.mapfStallSpeed))
    return "max_speed: " + number(body.maxSpeed) + " must be above mapf_stall_speed " +
           number(params.mapfStallSpeed) + " (the -MAPF trigger would take it for stalled)";
  const double crossing = params.cellSize / (kFallbackStepsPerCell * params.dt);
  if (behaviourOf(params.algorithm).fallback && !(body.maxSpeed >= crossing))
    return "max_speed: " + number(body.maxSpeed) + " is below " + number(crossing) +
           " m/s, a cell in " + number(kFallbackStepsPerCell) +
           " steps, which the -MAPF fallback's group deadlines assume";
  const double reach = body.radius + params.safetyMargin + trackingError;
  if (!(reach < 0.5 * params.cellSize)) {
    std::string what =
        "radius " + number(body.radius) + " plus safety margin " + number(params.safetyMargin);
    if (trackingError > 0.0) what += " plus tracking error " + number(trackingError);
    return "radius: " + what + " is " + number(reach) + " m, half a cell (" +
           number(0.5 * params.cellSize) + " m) or more: one-cell passages would close";
  }
  return std::nullopt;
}

}  // namespace corca
