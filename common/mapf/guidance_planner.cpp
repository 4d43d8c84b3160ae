#include "common/mapf/guidance_planner.h"

#include <algorithm>
#include <cstddef>
#include <limits>
#include <set>

#include "common/mapf/lacam.h"
#include "common/mapf/lns.h"
#include "common/mapf/mapf_graph.h"
#include "common/mapf/path_shape.h"

namespace corca {
namespace {

std::optional<std::string> invalidInput(const Grid& grid, const std::vector<Cell>& starts,
                                        const std::vector<Cell>& goals) {
  if (starts.size() != goals.size()) {
    return std::to_string(starts.size()) + " starts but " + std::to_string(goals.size()) + " goals";
  }
  std::set<Cell> seenStarts;
  std::set<Cell> seenGoals;
  for (std::size_t i = 0; i < starts.size(); ++i) {
    const std::string agent = "agent " + std::to_string(i);
    if (grid.blocked(starts[i])) return agent + " starts on blocked cell " + toString(starts[i]);
    if (grid.blocked(goals[i]))
      return agent + " has its goal on blocked cell " + toString(goals[i]);
    if (!seenStarts.insert(starts[i]).second) {
      return agent + " shares its start " + toString(starts[i]) + " with another agent";
    }
    if (!seenGoals.insert(goals[i]).second) {
      return agent + " shares its goal " + toString(goals[i]) + " with another agent";
    }
  }
  return std::nullopt;
}

// Steepest descent along the distance table: a shortest path, the same one on every call.
std::vector<Cell> descend(const mapf::MapfGraph& graph, const std::vector<int>& dist, int from) {
  const Grid& grid = graph.grid();
  std::vector<Cell> path{grid.cellOf(from)};
  if (dist[from] < 0) return path;
  for (int v = from; dist[v] > 0;) {
    for (int u : graph.neighbours(v)) {
      if (dist[u] == dist[v] - 1) {
        v = u;
        break;
      }
    }
    path.push_back(grid.cellOf(v));
  }
  return path;
}

}  // namespace

GuidanceResult planGuidance(const Grid& grid, const std::vector<Cell>& starts,
                            const std::vector<Cell>& goals, const GuidanceOptions& options) {
  GuidanceResult result;
  if (const auto problem = invalidInput(grid, starts, goals)) {
    result.failure = *problem;
    for (const Cell& s : starts) result.paths.push_back({s});
    return result;
  }
  const mapf::MapfGraph graph(grid);
  std::vector<int> startIds;
  std::vector<int> goalIds;
  for (std::size_t i = 0; i < starts.size(); ++i) {
    startIds.push_back(grid.index(starts[i]));
    goalIds.push_back(grid.index(goals[i]));
  }
  const mapf::DistanceTables dist(graph, goalIds);
  for (std::size_t i = 0; i < starts.size(); ++i) {
    const int d = dist.dist(static_cast<int>(i), startIds[i]);
    if (d < 0 && result.failure.empty()) {
      result.failure = "agent " + std::to_string(i) + " cannot reach its goal " +
                       toString(goals[i]) + " from " + toString(starts[i]);
    }
    result.sumOfShortest += std::max(d, 0);
  }

  mapf::LacamResult lacam;
  if (result.failure.empty()) {
    lacam = mapf::solveLacam(graph, dist, startIds, goalIds, options.maxLacamNodes, options.seed);
    result.lacamNodes = lacam.nodes;
    if (!lacam.solved) {
      result.failure = lacam.exhausted ? "LaCAM proved the instance unsolvable"
                                       : "LaCAM found no solution within " +
                                             std::to_string(options.maxLacamNodes) + " nodes";
    }
  }
  if (!result.failure.empty()) {
    for (std::size_t i = 0; i < starts.size(); ++i) {
      result.paths.push_back(descend(graph, dist.table(static_cast<int>(i)), startIds[i]));
    }
    return result;
  }

  // Configurations to per-agent paths, cut after each agent's final arrival.
  std::vector<std::vector<int>> paths(starts.size());
  for (std::size_t i = 0; i < starts.size(); ++i) {
    std::size_t last = lacam.configs.size() - 1;
    while (last > 0 && lacam.configs[last - 1][i] == goalIds[i]) --last;
    paths[i].reserve(last + 1);
    for (std::size_t t = 0; t <= last; ++t) paths[i].push_back(lacam.configs[t][i]);
  }
  lacam.configs.clear();
  lacam.configs.shrink_to_fit();

  mapf::LnsOptions lns;
  lns.iterations = options.lnsIterations;
  lns.neighbourhood = options.lnsNeighbourhood;
  // Saturating, so that "unlimited" budgets such as INT64_MAX stay unlimited.
  const std::int64_t cap = std::numeric_limits<std::int64_t>::max();
  const std::int64_t agents = std::max<std::int64_t>(static_cast<std::int64_t>(starts.size()), 1);
  const std::int64_t base = std::max<std::int64_t>(options.lnsExpansions, 0);
  const std::int64_t each = std::max<std::int64_t>(options.lnsExpansionsPerAgent, 0);
  const std::int64_t scaled = each > cap / agents ? cap : each * agents;
  lns.maxExpansions = scaled > cap - base ? cap : base + scaled;
  // A different stream from LaCAM's, still fixed by the one seed.
  lns.seed = options.seed ^ 0x6a09e667f3bcc909ULL;
  const std::vector<std::vector<Vec2>> shapes =
      options.shapeRadius > 0.0 ? mapf::anyAngleShapes(grid, starts, goals, options.shapeRadius)
                                : std::vector<std::vector<Vec2>>{};
  result.lnsIterationsRun = mapf::improveByLns(graph, dist, paths, lns, shapes).iterations;

  result.solved = true;
  result.paths.resize(paths.size());
  for (std::size_t i = 0; i < paths.size(); ++i) {
    result.sumOfCosts += static_cast<std::int64_t>(paths[i].size()) - 1;
    for (int v : paths[i]) result.paths[i].push_back(grid.cellOf(v));
  }
  return result;
}

}  // namespace corca
