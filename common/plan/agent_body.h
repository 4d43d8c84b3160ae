// Robots of different sizes and speeds in one fleet (issue 21 item 3): each agent's true radius
// and maximum speed, as the plan gives them (FleetPlan::bodies). The plan is authoritative: every
// process takes its robots' bodies, and its neighbours', from it. MovingAI scenarios give none,
// and every agent then has the run's `radius` and `max_speed`.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "common/config/params.h"
#include "common/map/scenario.h"

namespace corca {

struct AgentBody {
  double radius = 0.3;    // m, true: contacts are judged with it
  double maxSpeed = 1.0;  // m/s
};

// The run's parameters' body, or the scenario's own values where it gives them.
AgentBody bodyOf(const AgentTask& task, const Params& params);
std::vector<AgentBody> bodiesOf(const std::vector<AgentTask>& tasks, const Params& params);

// Agent `id`'s body, the parameters' where `bodies` has none for it (empty: a fleet of one kind).
AgentBody bodyAt(std::span<const AgentBody> bodies, std::size_t id, const Params& params);

// Every body is the parameters' (or there are none): the run goes exactly as without bodies.
bool uniformBodies(std::span<const AgentBody> bodies, const Params& params);

// `params` with the body's radius and maximum speed: what one agent decides with.
Params paramsFor(const Params& params, const AgentBody& body);

// The fastest maximum speed of the fleet (params' with no bodies): what bounds how far anyone
// moves in a step, for addressing bundles and ageing states.
double fastestSpeed(std::span<const AgentBody> bodies, const Params& params);

// The bodies' true radii, by id: what the referee judges contacts with (RunMonitor::useRadii).
std::vector<double> radiiOf(std::span<const AgentBody> bodies);

// The first unusable value of a body as "field: reason", or nullopt: a finite positive radius
// and speed (the speed at most max_speed's range), faster than the stall speeds that would count
// it stalled while it moves, for the -MAPF variants fast enough to cross a cell in 20 steps (the
// fallback's group deadlines assume it), and radius + safety margin + `trackingError` (differential
// bases' eps, 0 for holonomic ones) below half a cell, so that one-cell passages stay open to it.
std::optional<std::string> checkBody(const AgentBody& body, const Params& params,
                                     double trackingError = 0.0);

}  // namespace corca
