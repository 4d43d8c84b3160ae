#include "common/mapf/lns_neighbourhood.h"

#include <algorithm>
#include <cstddef>

namespace corca::mapf {
namespace {

// How many steps before and after its ideal time an occupant of the route counts as in the way.
constexpr int kTimeWindow = 2;

}  // namespace

NeighbourhoodPicker::NeighbourhoodPicker(const MapfGraph& graph, const DistanceTables& dist,
                                         int agentCount)
    : graph_(graph),
      dist_(dist),
      agentCount_(agentCount),
      tabu_(static_cast<std::size_t>(agentCount), 0),
      picked_(static_cast<std::size_t>(agentCount), 0) {}

int NeighbourhoodPicker::mostDelayed(const std::vector<std::vector<int>>& paths) {
  for (int attempt = 0; attempt < 2; ++attempt) {
    int best = -1;
    int bestDelay = 0;
    for (int i = 0; i < agentCount_; ++i) {
      if (tabu_[static_cast<std::size_t>(i)] != 0) continue;
      const auto& path = paths[static_cast<std::size_t>(i)];
      const int delay = static_cast<int>(path.size()) - 1 - dist_.dist(i, path.front());
      if (delay > bestDelay) {
        best = i;
        bestDelay = delay;
      }
    }
    if (best != -1) {
      tabu_[static_cast<std::size_t>(best)] = 1;
      return best;
    }
    std::fill(tabu_.begin(), tabu_.end(), 0);  // everyone delayed has had a turn
  }
  return -1;
}

std::vector<int> NeighbourhoodPicker::agentBased(const std::vector<std::vector<int>>& paths,
                                                 const ReservationTable& table, int size,
                                                 SplitMix64& rng) {
  size = std::min(size, agentCount_);
  std::vector<int> picked;
  const int agent = mostDelayed(paths);
  if (agent != -1) {
    const auto add = [&](int a) {
      if (a == -1 || static_cast<int>(picked.size()) >= size) return;
      if (picked_[static_cast<std::size_t>(a)] != 0) return;
      picked_[static_cast<std::size_t>(a)] = 1;
      picked.push_back(a);
    };
    add(agent);
    // Whoever passes the goal after the agent could first have arrived keeps it from parking
    // there early; without them in the neighbourhood its delay cannot shrink at all.
    const auto& own = paths[static_cast<std::size_t>(agent)];
    table.forEachVisitorFrom(own.back(), dist_.dist(agent, own.front()), add);
    // Walk the agent's shortest route down its distance table; ties go to a random neighbour so
    // repeated picks of the same agent explore different routes.
    int v = paths[static_cast<std::size_t>(agent)].front();
    for (int t = 0; static_cast<int>(picked.size()) < size; ++t) {
      for (int s = std::max(0, t - kTimeWindow); s <= t + kTimeWindow; ++s)
        add(table.occupant(v, s));
      const int d = dist_.dist(agent, v);
      if (d == 0) break;
      int next = -1;
      int ties = 0;
      for (int u : graph_.neighbours(v)) {
        if (dist_.dist(agent, u) != d - 1) continue;
        if (rng.below(++ties) == 0) next = u;
      }
      v = next;
    }
  }
  addRandom(picked, size, rng);
  return picked;
}

std::vector<int> NeighbourhoodPicker::random(int size, SplitMix64& rng) {
  std::vector<int> picked;
  addRandom(picked, std::min(size, agentCount_), rng);
  return picked;
}

void NeighbourhoodPicker::addRandom(std::vector<int>& picked, int size, SplitMix64& rng) {
  while (static_cast<int>(picked.size()) < size) {
    const int a = rng.below(agentCount_);
    if (picked_[static_cast<std::size_t>(a)] != 0) continue;
    picked_[static_cast<std::size_t>(a)] = 1;
    picked.push_back(a);
  }
  for (int a : picked) picked_[static_cast<std::size_t>(a)] = 0;
}

}  // namespace corca::mapf
