#include "common/fallback/fallback_solver.h"

#include <algorithm>
#include <set>

#include "common/fallback/fallback_window.h"
#include "common/fallback/start_assignment.h"
#include "common/mapf/guidance_planner.h"

namespace corca {
namespace {

// A window holds tens of agents at most; these budgets keep one solve in the low milliseconds
// while letting LNS straighten LaCAM's detours a little.
GuidanceOptions fallbackOptions(const StaticWorld& world, const FallbackGroupKey& group) {
  GuidanceOptions o;
  o.maxLacamNodes = 5000;
  o.lnsIterations = 50;
  o.lnsExpansions = 50000;
  o.lnsExpansionsPerAgent = 1000;
  o.seed = static_cast<std::uint64_t>(world.params.seed) * 1000003ULL +
           static_cast<std::uint64_t>(group.initiator) * 7919ULL +
           static_cast<std::uint64_t>(group.requestStep);
  return o;
}

// Non-members reported by any member, at the cells they were seen in; members are not obstacles.
std::vector<Cell> nonMemberCells(const Grid& map, const std::vector<FallbackJoin>& members) {
  std::set<std::int32_t> ids;
  for (const FallbackJoin& j : members) ids.insert(j.sender);
  std::set<std::int32_t> cells;
  for (const FallbackJoin& j : members)
    for (const SeenAgent& s : j.seen)
      if (!ids.count(s.id)) cells.insert(s.cell);
  std::vector<Cell> out;
  for (std::int32_t c : cells) out.push_back(map.cellOf(c));
  return out;
}

}  // namespace

FallbackSolve solveFallbackGroup(const StaticWorld& world, const FallbackGroupKey& group,
                                 std::int64_t step, const std::vector<FallbackJoin>& members) {
  const Grid& map = world.grid;
  FallbackSolve out;
  out.plan.sender = group.initiator;
  out.plan.group = group;
  for (const FallbackJoin& j : members)
    if (j.sender != group.initiator) out.plan.recipients.push_back(j.sender);

  std::vector<Cell> cells;
  for (const FallbackJoin& j : members) cells.push_back(map.cellAt(j.position));
  const FallbackWindow window = windowAround(map, cells, kFallbackWindowMargin);
  const WindowGrid instance = windowGrid(map, window, nonMemberCells(map, members));

  // Start cells, in the instance's frame.
  const Vec2 shift = map.cellMin(instance.origin);
  std::vector<Vec2> local;
  for (const FallbackJoin& j : members) local.push_back(j.position - shift);
  const auto starts = assignStartCells(instance.grid, local);
  if (!starts) {
    out.failure = "no start cell for every member";
    return out;
  }

  // Local goals: members whose own goal is in the instance keep it, and are served first.
  std::vector<Cell> desired;
  std::vector<int> order;
  std::vector<int> later;
  for (std::size_t i = 0; i < members.size(); ++i) {
    const FallbackJoin& j = members[i];
    const Cell goal = map.cellAt(j.goal);
    const Cell exit = routeExit(map, window, j.position, j.route);
    desired.push_back(exit);
    (exit == goal ? order : later).push_back(static_cast<int>(i));
  }
  order.insert(order.end(), later.begin(), later.end());
  const auto goals = distinctGoals(instance, desired, *starts, order);
  if (!goals) {
    out.failure = "no distinct local goals";
    return out;
  }

  std::vector<Cell> localGoals;
  for (const Cell& g : *goals) localGoals.push_back(instance.toLocal(g));
  const GuidanceResult r =
      planGuidance(instance.grid, *starts, localGoals, fallbackOptions(world, group));
  out.lacamNodes = r.lacamNodes;
  if (!r.solved) {
    out.failure = r.failure.empty() ? "no plan within the budget" : r.failure;
    return out;
  }
  std::size_t makespan = 0;
  for (std::size_t i = 0; i < members.size(); ++i) {
    MemberPath p;
    p.agent = members[i].sender;
    for (const Cell& c : r.paths[i]) p.cells.push_back(map.index(instance.toMap(c)));
    makespan = std::max(makespan, p.cells.size());
    out.plan.paths.push_back(std::move(p));
  }
  out.plan.solved = true;
  out.plan.deadline =
      step + kFallbackStartSteps + kFallbackStepsPerMove * static_cast<std::int64_t>(makespan);
  return out;
}

}  // namespace corca
