#include "common/mapf/conflicts.h"

#include <algorithm>
#include <cstddef>
#include <map>

namespace corca {
namespace {

Cell at(const std::vector<Cell>& path, std::size_t t) {
  return t < path.size() ? path[t] : path.back();
}

}  // namespace

std::optional<std::string> findConflict(const std::vector<std::vector<Cell>>& paths) {
  std::size_t horizon = 0;
  for (std::size_t i = 0; i < paths.size(); ++i) {
    if (paths[i].empty()) return "agent " + std::to_string(i) + " has an empty path";
    horizon = std::max(horizon, paths[i].size());
  }
  // Beyond the longest path nothing moves, so the last time step decides everything after it.
  std::map<Cell, std::size_t> occupant;
  std::map<Cell, std::size_t> nextOccupant;
  for (std::size_t t = 0; t < horizon; ++t) {
    occupant.clear();
    for (std::size_t i = 0; i < paths.size(); ++i) {
      const Cell c = at(paths[i], t);
      const auto [it, inserted] = occupant.emplace(c, i);
      if (!inserted) {
        const std::size_t j = it->second;
        const bool parked = t >= paths[j].size() || t >= paths[i].size();
        return "vertex conflict: agents " + std::to_string(j) + " and " + std::to_string(i) +
               " at " + toString(c) + " at time " + std::to_string(t) +
               (parked ? " (one of them parked at its goal)" : "");
      }
    }
    if (t + 1 == horizon) break;
    nextOccupant.clear();
    for (std::size_t i = 0; i < paths.size(); ++i) nextOccupant.emplace(at(paths[i], t + 1), i);
    for (std::size_t i = 0; i < paths.size(); ++i) {
      const Cell from = at(paths[i], t);
      const Cell to = at(paths[i], t + 1);
      if (from == to) continue;
      // Agent i moves from -> to; a swap partner is whoever is at `to` now and at `from` next.
      const auto now = occupant.find(to);
      const auto next = nextOccupant.find(from);
      if (now != occupant.end() && next != nextOccupant.end() && now->second == next->second) {
        const std::size_t j = now->second;
        return "swap conflict: agents " + std::to_string(std::min(i, j)) + " and " +
               std::to_string(std::max(i, j)) + " exchange " + toString(from) + " and " +
               toString(to) + " between times " + std::to_string(t) + " and " +
               std::to_string(t + 1);
      }
    }
  }
  return std::nullopt;
}

}  // namespace corca
