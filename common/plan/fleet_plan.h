// Pre-processing, the paper's Algorithm 2: guidance paths from a MAPF planner, corridors and the
// dependency groups over them, and string-pulled waypoints. For plain ORCA* the waypoints are
// Theta* paths instead. The coordinator computes this once and hands each agent its part.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "common/corridors/dependency_groups.h"
#include "common/map/scenario.h"
#include "common/mapf/guidance_planner.h"
#include "common/plan/agent_body.h"
#include "common/plan/agent_plan.h"
#include "common/world/static_world.h"

namespace corca {

struct GuidanceSummary {
  bool used = false;    // the algorithm plans guidance at all
  bool solved = false;  // the MAPF planner found a conflict-free solution
  std::string failure;  // why not; the run then follows individual shortest paths
  std::int64_t sumOfCosts = 0;
  std::int64_t sumOfShortest = 0;
};

struct FleetPlan {
  std::vector<AgentPlan> agents;
  GuidanceSummary guidance;
  // members[c][d]: agents crossing corridor c in direction d (empty without dependencies).
  std::vector<std::array<std::vector<int>, 2>> dependencyGroups;
  // Per agent, its true radius and maximum speed (issue 21 item 3); empty, or every one the
  // run's parameters, for a fleet of one kind of robot.
  std::vector<AgentBody> bodies;
};

// Agents whose paths start inside one corridor in opposite directions would both hold it from the
// start (docs/corridor-tokens.md, "Starting inside"). Where the planner backs one of them out of
// it first, that way out is kept, though it is a loop of its path; where opposite directions
// still start inside, markStartsBehind decides.
// Throws InputError naming the agent when a goal cannot be reached.
FleetPlan preprocess(const StaticWorld& world, const std::vector<AgentTask>& tasks,
                     const GuidanceOptions& options = GuidanceOptions{});

// AgentPlan::startsBehind from the plans' traversals: where agents start inside one corridor in
// opposite directions, the direction of the agent that leaves it first in the plan (ties: the
// lower id) holds it, and the agents of the other direction start behind. A plan read from a file
// gets it the same way, so saved plans and DDS fleets behave as the in-process run.
void markStartsBehind(std::vector<AgentPlan>& agents);

}  // namespace corca
