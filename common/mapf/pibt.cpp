#include "common/mapf/pibt.h"

#include <algorithm>
#include <array>
#include <cstddef>

namespace corca::mapf {

Pibt::Pibt(const MapfGraph& graph, const DistanceTables& dist)
    : graph_(graph),
      dist_(dist),
      occupiedNow_(static_cast<std::size_t>(graph.cellCount()), -1),
      occupiedNext_(static_cast<std::size_t>(graph.cellCount()), -1),
      swap_(graph, dist, occupiedNow_) {}

bool Pibt::generate(const std::vector<int>& from, const std::vector<int>& order,
                    const std::vector<StepConstraint>& constraints, SplitMix64& rng,
                    std::vector<int>& to) {
  from_ = &from;
  to_ = &to;
  rng_ = &rng;
  to.assign(from.size(), -1);
  for (std::size_t i = 0; i < from.size(); ++i) occupiedNow_[from[i]] = static_cast<int>(i);
  bool ok = applyConstraints(constraints);
  for (std::size_t k = 0; ok && k < order.size(); ++k) {
    const int agent = order[k];
    // An agent that fails with nobody above it in the inheritance chain has no fallback left.
    if (to[agent] == -1 && !push(agent)) ok = false;
  }
  clear();
  return ok;
}

bool Pibt::applyConstraints(const std::vector<StepConstraint>& constraints) {
  std::vector<int>& to = *to_;
  for (const auto& [agent, vertex] : constraints) {
    if (occupiedNext_[vertex] != -1) return false;
    const int there = occupiedNow_[vertex];
    if (there != -1 && there != agent && to[there] == (*from_)[agent]) return false;
    occupiedNext_[vertex] = agent;
    to[agent] = vertex;
  }
  return true;
}

bool Pibt::push(int agent) {
  const std::vector<int>& from = *from_;
  std::vector<int>& to = *to_;
  const int here = from[agent];
  const std::span<const int> nb = graph_.neighbours(here);

  struct Candidate {
    double key;
    int vertex;
  };
  std::array<Candidate, 5> candidates{};
  std::size_t count = 0;
  // The fractional tie-breaker never reorders vertices of different distance.
  for (int v : nb) candidates[count++] = {dist_.dist(agent, v) + rng_->unit(), v};
  candidates[count++] = {dist_.dist(agent, here) + rng_->unit(), here};
  const auto end = candidates.begin() + static_cast<std::ptrdiff_t>(count);
  // At most five entries: an insertion sort, with exact ties broken by vertex rather than left to
  // the library (and clear of GCC 12's false -Warray-bounds on std::sort over a small array).
  const auto before = [](const Candidate& a, const Candidate& b) {
    return a.key != b.key ? a.key < b.key : a.vertex < b.vertex;
  };
  for (std::size_t i = 1; i < count; ++i) {
    for (std::size_t j = i; j > 0 && before(candidates[j], candidates[j - 1]); --j) {
      std::swap(candidates[j], candidates[j - 1]);
    }
  }
  const int partner = swapPartner(agent, candidates[0].vertex);
  // Backing off means trying the candidates from the worst; the partner then follows.
  if (partner != -1) std::reverse(candidates.begin(), end);

  for (std::size_t k = 0; k < count; ++k) {
    const int v = candidates[k].vertex;
    if (occupiedNext_[v] != -1) continue;
    const int there = occupiedNow_[v];
    if (there != -1 && there != agent && to[there] == here) continue;  // would swap
    occupiedNext_[v] = agent;
    to[agent] = v;
    // Priority inheritance: the occupant must leave v, or agent tries its next candidate
    // (the occupant then stays on v, which it has just reserved for itself).
    if (there != -1 && there != agent && to[there] == -1 && !push(there)) continue;
    if (k == 0 && partner != -1 && to[partner] == -1 && occupiedNext_[here] == -1) {
      occupiedNext_[here] = partner;
      to[partner] = here;
    }
    return true;
  }
  occupiedNext_[here] = agent;
  to[agent] = here;
  return false;
}

int Pibt::swapPartner(int agent, int target) const {
  const int here = (*from_)[agent];
  if (target == here) return -1;
  // Head-on: the agent on the target wants to come this way through a corridor.
  const int ahead = occupiedNow_[target];
  if (ahead != -1 && (*to_)[ahead] == -1 && swap_.required(agent, ahead, here, target) &&
      swap_.possible(target, here)) {
    return ahead;
  }
  // Clearing the way: someone next to the agent would follow it onto the target only to face it
  // head-on there, so the agent steps aside now and lets it pass.
  for (int u : graph_.neighbours(here)) {
    const int behind = occupiedNow_[u];
    if (behind == -1 || u == target) continue;
    if (swap_.required(behind, agent, here, target) && swap_.possible(target, here)) return behind;
  }
  return -1;
}

void Pibt::clear() {
  for (std::size_t i = 0; i < from_->size(); ++i) {
    occupiedNow_[(*from_)[i]] = -1;
    if ((*to_)[i] != -1) occupiedNext_[(*to_)[i]] = -1;
  }
}

}  // namespace corca::mapf
