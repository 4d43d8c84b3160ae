#include "common/plan/fleet_plan.h"

#include <algorithm>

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
    auto path =
        thetaStarPath(world.grid, tasks[i].start, tasks[i].goal, world.params.velocityRadius());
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
  std::vector<Vec2> waypoints =
      stringPull(world.grid, {path.begin(), path.begin() + 1}, world.params.velocityRadius());
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
    const std::vector<Cell> piece(path.begin() + static_cast<std::ptrdiff_t>(cuts[k]),
                                  path.begin() + static_cast<std::ptrdiff_t>(cuts[k + 1]) + 1);
    const std::vector<Vec2> pulled = stringPull(world.grid, piece, world.params.velocityRadius());
    // Each piece starts where the previous one ended.
    waypoints.insert(waypoints.end(), pulled.begin() + 1, pulled.end());
  }
  if (waypoints.empty()) return {task.start, task.goal};
  waypoints.front() = task.start;
  if (waypoints.size() == 1) waypoints.push_back(task.goal);
  waypoints.back() = task.goal;
  return waypoints;
}

}  // namespace

FleetPlan preprocess(const StaticWorld& world, const std::vector<AgentTask>& tasks,
                     const GuidanceOptions& options) {
  const Behaviour behaviour = behaviourOf(world.params.algorithm);
  if (!behaviour.guidance) return planThetaStar(world, tasks);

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
  plan.guidance = GuidanceSummary{true, guidance.solved, guidance.failure, guidance.sumOfCosts,
                                  guidance.sumOfShortest};
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    if (guidance.paths.size() <= i || guidance.paths[i].empty()) {
      throw InputError("plan", 0,
                       "agent " + std::to_string(i) + ": no path from its start to its goal");
    }
  }
  // The summary above reports the planner's own paths; agents follow them without loops.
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
  return plan;
}

}  // namespace corca
