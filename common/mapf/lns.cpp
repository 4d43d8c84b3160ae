#include "common/mapf/lns.h"

#include <algorithm>
#include <cstddef>
#include <numeric>
#include <span>

#include "common/mapf/lns_neighbourhood.h"
#include "common/mapf/reservation_table.h"
#include "common/mapf/sipp.h"
#include "common/random/splitmix64.h"

namespace corca::mapf {
namespace {

// One search may spend this many expansions per time step it is allowed to take, so a hopeless
// one gives up before eating the budget of many useful ones. Successful searches on crowded
// benchmark maps need about 2 to 12 per step; a tighter cap starves the bottleneck (gap) maps,
// a looser one wastes the budget on the dense warehouse.
constexpr std::int64_t kSearchExpansionsPerStep = 16;
constexpr std::int64_t kMinSearchExpansions = 1024;

std::int64_t cost(const std::vector<int>& path) {
  return static_cast<std::int64_t>(path.size()) - 1;
}

class Lns {
 public:
  Lns(const MapfGraph& graph, const DistanceTables& dist, std::vector<std::vector<int>>& paths,
      const LnsOptions& options, const std::vector<std::vector<Vec2>>& shapes)
      : graph_(graph),
        dist_(dist),
        paths_(paths),
        options_(options),
        shapes_(shapes),
        table_(graph.cellCount()),
        sipp_(graph),
        picker_(graph, dist, static_cast<int>(paths.size())),
        rng_(options.seed) {
    for (std::size_t i = 0; i < paths.size(); ++i) table_.add(static_cast<int>(i), paths[i]);
    shortest_.resize(paths.size());
    for (std::size_t i = 0; i < paths.size(); ++i) {
      shortest_[i] = dist.dist(static_cast<int>(i), paths[i].front());
    }
  }

  LnsStats run();

 private:
  bool replan(const std::vector<int>& agents);
  void reshape();
  // Gives up after this many expansions, so one hopeless search cannot eat the budget of many.
  static std::int64_t searchBudget(std::int64_t maxArrival) {
    return std::max(kMinSearchExpansions, kSearchExpansionsPerStep * (maxArrival + 1));
  }
  std::span<const Vec2> shapeOf(int agent) const {
    const auto i = static_cast<std::size_t>(agent);
    return i < shapes_.size() ? std::span<const Vec2>(shapes_[i]) : std::span<const Vec2>();
  }

  const MapfGraph& graph_;
  const DistanceTables& dist_;
  std::vector<std::vector<int>>& paths_;
  const LnsOptions& options_;
  const std::vector<std::vector<Vec2>>& shapes_;
  ReservationTable table_;
  Sipp sipp_;
  NeighbourhoodPicker picker_;
  SplitMix64 rng_;
  std::vector<std::int64_t> shortest_;
  LnsStats stats_;
};

LnsStats Lns::run() {
  if (paths_.empty()) return stats_;
  std::int64_t delay = 0;
  for (std::size_t i = 0; i < paths_.size(); ++i) delay += cost(paths_[i]) - shortest_[i];
  const int size = std::max(1, options_.neighbourhood);
  while (stats_.iterations < options_.iterations && delay > 0 &&
         stats_.expansions < options_.maxExpansions) {
    // Alternating the two heuristics stands in for the paper's adaptive choice between them:
    // agent-based targets the worst delays, random keeps the search from fixating on them.
    const std::vector<int> agents = stats_.iterations % 2 == 0
                                        ? picker_.agentBased(paths_, table_, size, rng_)
                                        : picker_.random(size, rng_);
    ++stats_.iterations;
    std::int64_t before = 0;
    for (int a : agents) before += cost(paths_[static_cast<std::size_t>(a)]);
    if (!replan(agents)) continue;
    std::int64_t after = 0;
    for (int a : agents) after += cost(paths_[static_cast<std::size_t>(a)]);
    delay -= before - after;
    ++stats_.accepted;
  }
  if (!shapes_.empty()) reshape();
  return stats_;
}

// One agent at a time against everyone else, allowed its current arrival: the search finds that
// arrival or an earlier one, so the sum of costs never grows and the solution stays conflict-free.
void Lns::reshape() {
  for (std::size_t i = 0; i < paths_.size(); ++i) {
    const int a = static_cast<int>(i);
    table_.remove(a, paths_[i]);
    const std::int64_t arrival = cost(paths_[i]);
    SippResult found = sipp_.plan(table_, dist_.table(a), paths_[i].front(), paths_[i].back(),
                                  static_cast<int>(arrival), searchBudget(arrival), shapeOf(a));
    stats_.expansions += found.expansions;
    if (found.found && found.path != paths_[i]) {
      paths_[i] = std::move(found.path);
      ++stats_.reshaped;
    }
    table_.add(a, paths_[i]);
  }
}

// Replans `agents` in a random order, each against everyone else; keeps the new paths only when
// their sum of costs is lower, otherwise restores the old ones.
bool Lns::replan(const std::vector<int>& agents) {
  std::int64_t budget = -1;  // largest sum of new costs that still improves
  std::int64_t lowerBound = 0;
  for (int a : agents) {
    const auto i = static_cast<std::size_t>(a);
    budget += cost(paths_[i]);
    lowerBound += shortest_[i];
    table_.remove(a, paths_[i]);
  }
  std::vector<int> order = agents;
  rng_.shuffle(order);
  std::vector<std::vector<int>> fresh;
  fresh.reserve(order.size());
  bool ok = true;
  for (int a : order) {
    const auto i = static_cast<std::size_t>(a);
    lowerBound -= shortest_[i];
    // The others still to plan need at least their shortest paths, so this agent may use the rest.
    const std::int64_t maxArrival = budget - lowerBound;
    const std::int64_t left = options_.maxExpansions - stats_.expansions;
    if (maxArrival < shortest_[i] || left <= 0) {
      ok = false;
      break;
    }
    SippResult found = sipp_.plan(table_, dist_.table(a), paths_[i].front(), paths_[i].back(),
                                  static_cast<int>(maxArrival),
                                  std::min(left, searchBudget(maxArrival)), shapeOf(a));
    stats_.expansions += found.expansions;
    if (!found.found) {
      ok = false;
      break;
    }
    budget -= cost(found.path);
    table_.add(a, found.path);
    fresh.push_back(std::move(found.path));
  }
  for (std::size_t k = 0; k < fresh.size(); ++k) {
    const auto i = static_cast<std::size_t>(order[k]);
    if (ok) {
      paths_[i] = std::move(fresh[k]);
    } else {
      table_.remove(order[k], fresh[k]);
    }
  }
  if (!ok) {
    for (int a : agents) table_.add(a, paths_[static_cast<std::size_t>(a)]);
  }
  return ok;
}

}  // namespace

LnsStats improveByLns(const MapfGraph& graph, const DistanceTables& dist,
                      std::vector<std::vector<int>>& paths, const LnsOptions& options,
                      const std::vector<std::vector<Vec2>>& shapes) {
  Lns lns(graph, dist, paths, options, shapes);
  return lns.run();
}

}  // namespace corca::mapf
