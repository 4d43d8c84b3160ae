#include "common/mapf/reservation_table.h"

#include <algorithm>
#include <cstddef>

namespace corca::mapf {
namespace {

// Calls visit(vertex, begin, end) for each maximal run of one vertex in the path before the final
// arrival, which is parking rather than a stay.
template <typename Visit>
void forEachStay(const std::vector<int>& path, Visit visit) {
  const int arrival = static_cast<int>(path.size()) - 1;
  for (int t = 0; t < arrival;) {
    int end = t;
    while (end + 1 < arrival && path[end + 1] == path[t]) ++end;
    visit(path[t], t, end);
    t = end + 1;
  }
}

}  // namespace

ReservationTable::ReservationTable(int cellCount)
    : stays_(static_cast<std::size_t>(cellCount)),
      parkedFrom_(static_cast<std::size_t>(cellCount), kNever),
      parkedAgent_(static_cast<std::size_t>(cellCount), -1) {}

void ReservationTable::add(int agent, const std::vector<int>& path) {
  forEachStay(path, [&](int v, int begin, int end) {
    auto& stays = stays_[v];
    const auto at = std::upper_bound(stays.begin(), stays.end(), begin,
                                     [](int time, const Stay& s) { return time < s.begin; });
    stays.insert(at, {begin, end, agent});
  });
  parkedFrom_[path.back()] = static_cast<int>(path.size()) - 1;
  parkedAgent_[path.back()] = agent;
}

void ReservationTable::remove(int agent, const std::vector<int>& path) {
  forEachStay(path, [&](int v, int begin, int /*end*/) {
    auto& stays = stays_[v];
    auto it = std::lower_bound(stays.begin(), stays.end(), begin,
                               [](const Stay& s, int time) { return s.begin < time; });
    for (; it != stays.end() && it->begin == begin; ++it) {
      if (it->agent == agent) {
        stays.erase(it);
        break;
      }
    }
  });
  if (parkedAgent_[path.back()] == agent) {
    parkedFrom_[path.back()] = kNever;
    parkedAgent_[path.back()] = -1;
  }
}

std::vector<ReservationTable::Stay>::const_iterator ReservationTable::firstEndingFrom(int v,
                                                                                      int t) const {
  const auto& stays = stays_[v];
  // Disjoint stays sorted by begin are sorted by end too.
  return std::lower_bound(stays.begin(), stays.end(), t,
                          [](const Stay& s, int time) { return s.end < time; });
}

int ReservationTable::occupant(int v, int t) const {
  if (t >= parkedFrom_[v]) return parkedAgent_[v];
  const auto it = firstEndingFrom(v, t);
  return it != stays_[v].end() && it->begin <= t ? it->agent : -1;
}

bool ReservationTable::canMove(int u, int v, int t) const {
  if (occupant(v, t + 1) != -1) return false;
  if (u == v) return true;
  const int other = occupant(v, t);
  return other == -1 || occupant(u, t + 1) != other;
}

std::optional<SafeInterval> ReservationTable::safeIntervalFrom(int v, int t) const {
  const auto& stays = stays_[v];
  auto it = firstEndingFrom(v, t);
  int begin = t;
  // Stays of different agents can follow each other without a gap.
  for (; it != stays.end() && it->begin <= begin; ++it) begin = it->end + 1;
  if (begin >= parkedFrom_[v]) return std::nullopt;
  if (it != stays.end()) return SafeInterval{begin, it->begin - 1};
  return SafeInterval{begin, parkedFrom_[v] == kNever ? kNever : parkedFrom_[v] - 1};
}

}  // namespace corca::mapf
