#include "common/plan/fleet_plan.h"

#include <algorithm>
#include <map>

#include "common/config/behaviour.h"
#include "common/map/input_error.h"
#include "common/planning/path_revisits.h"
#include "common/planning/string_pull.h"
#include "common/planning/theta_star.h"

namespace corca {
namespace {

FleetPlan planThetaStar(const StaticWorld& world, const std::vector<AgentTask>& tasks) {
  FleetPlan plan;
  plan.agents.reserve(tasks.size());
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    // Each agent's path keeps its own radius plus the margin clear of walls.
    const double clearance = bodyOf(tasks[i], world.params).radius + world.params.safetyMargin;
    auto path = thetaStarPath(world.grid, tasks[i].start, tasks[i].goal, clearance);
    if (!path)
      throw InputError("plan", 0,
                       "agent " + std::to_string(i) + ": no path from its start to its goal");
    plan.agents.push_back(AgentPlan{std::move(*path), {}, {}});
  }
  return plan;
}

// The guidance path as waypoints; the exact start and goal replace their cells' centres. The
// first and last cell of each claimed corridor visit stay waypoints, so agents aim into a corridor
// through its mouth instead of cutting across towards a point beyond it.
std::vector<Vec2> waypointsAlong(const StaticWorld& world, const std::vector<Cell>& path,
                                 const AgentTask& task, const std::vector<Traversal>& traversals) {
  if (path.empty()) return {task.start, task.goal};
  std::vector<std::size_t> cuts{0};
  for (const Traversal& t : traversals) {
    cuts.push_back(static_cast<std::size_t>(t.firstPathIndex));
    cuts.push_back(static_cast<std::size_t>(t.lastPathIndex));
  }
  cuts.push_back(path.size() - 1);
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
  // Pulled with the agent's own radius plus the margin.
  const double clearance = bodyOf(task, world.params).radius + world.params.safetyMargin;
  std::vector<Vec2> waypoints = stringPull(world.grid, {path.begin(), path.begin() + 1}, clearance);
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
    const std::vector<Cell> piece(path.begin() + static_cast<std::ptrdiff_t>(cuts[k]),
                                  path.begin() + static_cast<std::ptrdiff_t>(cuts[k + 1]) + 1);
    const std::vector<Vec2> pulled = stringPull(world.grid, piece, clearance);
    // Each piece starts where the previous one ended.
    waypoints.insert(waypoints.end(), pulled.begin() + 1, pulled.end());
  }
  if (waypoints.empty()) return {task.start, task.goal};
  waypoints.front() = task.start;
  if (waypoints.size() == 1) waypoints.push_back(task.goal);
  waypoints.back() = task.goal;
  return waypoints;
}

// The direction of the traversal `path` starts inside a corridor with; -1: it starts outside.
int startDirection(const CorridorMap& corridors, const std::vector<Cell>& path) {
  // A path of one cell goes nowhere: parked from the start, it holds nothing (corridor_tracker.h).
  if (path.size() < 2 || corridors.corridorAt(path.front()) < 0) return -1;
  return corridorTraversals(corridors, path).front().direction;
}

// The planner's path `raw`, its way out of the corridor it starts in kept as planned, its loops
// cut before and after that; the cells before it left stay in the order of the plan.
std::vector<Cell> keepingTheWayOut(const CorridorMap& corridors, const std::vector<Cell>& raw) {
  const int start = corridors.corridorAt(raw.front());
  std::size_t out = 0;
  while (out < raw.size() && corridors.corridorAt(raw[out]) == start) ++out;
  if (out == raw.size()) return withoutRevisits(raw);
  std::vector<Cell> path = withoutRevisits({raw.begin(), raw.begin() + out});
  const std::vector<Cell> rest = withoutRevisits({raw.begin() + out, raw.end()});
  path.insert(path.end(), rest.begin(), rest.end());
  return path;
}

// The paths agents follow: the planner's without their loops (a continuous agent keeps no
// schedule), except where two agents start inside one corridor in opposite directions. Cut, the
// loop by which the planner took one of them out of the corridor and back, to let the other
// through, would leave both facing each other inside from the start, and with both holding the
// corridor (they start inside) the agents queued at both ends would wait for them for good.
void followedPaths(const CorridorMap& corridors, std::vector<std::vector<Cell>>& paths) {
  const std::vector<std::vector<Cell>> raw = paths;
  std::vector<int> direction(paths.size(), -1);
  // Per corridor, the agents that start inside it.
  std::map<int, std::vector<std::size_t>> startsIn;
  for (std::size_t i = 0; i < paths.size(); ++i) {
    paths[i] = withoutRevisits(raw[i]);
    direction[i] = startDirection(corridors, paths[i]);
    if (direction[i] >= 0) startsIn[corridors.corridorAt(paths[i].front())].push_back(i);
  }
  for (const auto& [corridor, agents] : startsIn) {
    int seen = 0;
    for (const std::size_t i : agents) seen |= 1 << direction[i];
    if (seen != 3) continue;
    for (const std::size_t i : agents) {
      std::vector<Cell> planned = keepingTheWayOut(corridors, raw[i]);
      if (startDirection(corridors, planned) != direction[i]) paths[i] = std::move(planned);
    }
  }
}

}  // namespace

FleetPlan preprocess(const StaticWorld& world, const std::vector<AgentTask>& tasks,
                     const GuidanceOptions& options) {
  const Behaviour behaviour = behaviourOf(world.params.algorithm);
  if (!behaviour.guidance) {
    FleetPlan plan = planThetaStar(world, tasks);
    plan.bodies = bodiesOf(tasks, world.params);
    return plan;
  }

  std::vector<Cell> starts;
  std::vector<Cell> goals;
  for (const AgentTask& t : tasks) {
    starts.push_back(world.grid.cellAt(t.start));
    goals.push_back(world.grid.cellAt(t.goal));
  }
  GuidanceOptions shaped = options;
  shaped.shapeRadius = world.params.velocityRadius();
  GuidanceResult guidance = planGuidance(world.grid, starts, goals, shaped);
  FleetPlan plan;
  plan.bodies = bodiesOf(tasks, world.params);
  plan.guidance = GuidanceSummary{true, guidance.solved, guidance.failure, guidance.sumOfCosts,
                                  guidance.sumOfShortest};
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    if (guidance.paths.size() <= i || guidance.paths[i].empty()) {
      throw InputError("plan", 0,
                       "agent " + std::to_string(i) + ": no path from its start to its goal");
    }
  }
  // The summary above reports the planner's own paths; agents follow them without loops.
  if (behaviour.dependencies)
    followedPaths(world.corridors, guidance.paths);
  else
    for (std::vector<Cell>& path : guidance.paths) path = withoutRevisits(path);
  DependencyGroups groups;
  if (behaviour.dependencies) groups = buildDependencyGroups(world.corridors, guidance.paths);
  plan.agents.reserve(tasks.size());
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    AgentPlan agent;
    if (behaviour.dependencies) agent.traversals = groups.traversalsByAgent[i];
    agent.waypoints = waypointsAlong(world, guidance.paths[i], tasks[i], agent.traversals);
    agent.guidance = std::move(guidance.paths[i]);
    plan.agents.push_back(std::move(agent));
  }
  plan.dependencyGroups = std::move(groups.members);
  markStartsBehind(plan.agents);
  return plan;
}

void markStartsBehind(std::vector<AgentPlan>& agents) {
  // Per corridor, the agents whose path starts inside it and goes somewhere.
  std::map<int, std::vector<std::size_t>> startsIn;
  for (std::size_t i = 0; i < agents.size(); ++i) {
    AgentPlan& a = agents[i];
    a.startsBehind = false;
    if (a.guidance.size() < 2 || a.traversals.empty() || a.traversals.front().entersFromOutside)
      continue;
    startsIn[a.traversals.front().corridor].push_back(i);
  }
  for (const auto& [corridor, starting] : startsIn) {
    int seen = 0;
    for (const std::size_t i : starting) seen |= 1 << agents[i].traversals.front().direction;
    if (seen != 3) continue;
    // The direction of the agent that leaves first in the plan holds the corridor.
    std::size_t first = starting.front();
    for (const std::size_t i : starting)
      if (agents[i].traversals.front().lastPathIndex <
          agents[first].traversals.front().lastPathIndex)
        first = i;
    const int holding = agents[first].traversals.front().direction;
    for (const std::size_t i : starting)
      agents[i].startsBehind = agents[i].traversals.front().direction != holding;
  }
}

}  // namespace corca
