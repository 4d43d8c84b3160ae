// The space-time reservation table of prioritised planning (Silver 2005), as MAPF-LNS uses it to
// replan a neighbourhood against everyone else: per cell, who is there when, and who has parked.
#pragma once

#include <climits>
#include <iterator>
#include <optional>
#include <vector>

namespace corca::mapf {

// Times [begin, end] at which a vertex is free; end == ReservationTable::kNever: for good.
struct SafeInterval {
  int begin;
  int end;
};

class ReservationTable {
 public:
  static constexpr int kNever = INT_MAX;

  explicit ReservationTable(int cellCount);

  // path[t] = vertex at time t; the agent stays at path.back() forever after. Paths added must
  // not conflict with each other.
  void add(int agent, const std::vector<int>& path);
  // Exactly undoes add(agent, path).
  void remove(int agent, const std::vector<int>& path);

  // The agent at vertex v at time t (parked ones included), or -1.
  int occupant(int v, int t) const;
  // Whether moving from u at time t to v at time t + 1 meets nobody: v is free at t + 1 and
  // nobody crosses the same edge the other way.
  bool canMove(int u, int v, int t) const;
  // The part from t on of the first safe interval of v that ends at or after t: begin is the
  // first free time >= t. nullopt when v is never free again from t on.
  std::optional<SafeInterval> safeIntervalFrom(int v, int t) const;
  // Calls visit(interval, before) for the safe intervals of v from time `from` on, in time order,
  // as long as they begin by `until` and visit returns true. Each interval's begin is clipped to
  // `from`; `before` is the agent at v just before begin, or -1. One search, then a walk.
  template <typename Visit>
  void forEachSafeInterval(int v, int from, long long until, Visit visit) const;
  // Calls visit(agent) for each stay at v (parking excluded) that lasts until `from` or later,
  // in time order.
  template <typename Visit>
  void forEachVisitorFrom(int v, int from, Visit visit) const {
    for (auto it = firstEndingFrom(v, from); it != stays_[v].end(); ++it) visit(it->agent);
  }
  // Whether an agent arriving at v at time t may stay there for good: nobody passes v later.
  bool canPark(int v, int t) const { return parkedFrom_[v] == kNever && lastPass(v) < t; }
  // The last time someone is at v before parking (-1 if never); parked agents do not count.
  int lastPass(int v) const { return stays_[v].empty() ? -1 : stays_[v].back().end; }
  // When the agent parked at v arrived there, or kNever when none is.
  int parkedFrom(int v) const { return parkedFrom_[v]; }

 private:
  // One agent at one vertex for the times [begin, end]: waits are stored as one entry, so a
  // lookup costs the same however long others wait.
  struct Stay {
    int begin;
    int end;
    int agent;
  };
  // The first stay at v that ends at or after t.
  std::vector<Stay>::const_iterator firstEndingFrom(int v, int t) const;

  std::vector<std::vector<Stay>> stays_;  // per vertex, disjoint and sorted, parking excluded
  std::vector<int> parkedFrom_;           // per vertex: when its parked agent arrived, or kNever
  std::vector<int> parkedAgent_;
};

template <typename Visit>
void ReservationTable::forEachSafeInterval(int v, int from, long long until, Visit visit) const {
  const auto& stays = stays_[v];
  auto it = firstEndingFrom(v, from);
  int begin = from;
  int before = it != stays.begin() && std::prev(it)->end == from - 1 ? std::prev(it)->agent : -1;
  const int parked = parkedFrom_[v];
  for (;;) {
    // Stays of different agents can follow each other without a gap.
    for (; it != stays.end() && it->begin <= begin; ++it) {
      begin = it->end + 1;
      before = it->agent;
    }
    if (begin >= parked || begin > until) return;
    const int end = it != stays.end() ? it->begin - 1 : (parked == kNever ? kNever : parked - 1);
    if (!visit(SafeInterval{begin, end}, before) || end == kNever) return;
    begin = end + 1;
  }
}

}  // namespace corca::mapf
