#include "common/mapf/sipp.h"

#include <algorithm>

#include "common/mapf/path_shape.h"

namespace corca::mapf {
namespace {

// Heap order: true when `a` is expanded after `b`. Nearer the goal first on equal f dives along
// one path, and heads for the goal across the plateau f = earliestPark where waiting for others
// to pass the goal makes many states equally good. Among states as near, the one nearest the
// shape goes first, so the dive follows it; the node index settles the rest.
bool expandsLater(const auto& a, const auto& b) {
  if (a.f != b.f) return a.f > b.f;
  if (a.h != b.h) return a.h > b.h;
  if (a.offset != b.offset) return a.offset > b.offset;
  return a.node > b.node;
}

}  // namespace

double Sipp::offset(int v) {
  if (shape_.empty()) return 0.0;
  const auto i = static_cast<std::size_t>(v);
  if (offsetSearch_[i] != search_) {
    const Grid& grid = graph_.grid();
    offsets_[i] = offsetFromShape(shape_, grid.centre(grid.cellOf(v)));
    offsetSearch_[i] = search_;
  }
  return offsets_[i];
}

void Sipp::reach(int vertex, int arrival, int intervalEnd, int parent, int f, int h) {
  const std::int64_t key = static_cast<std::int64_t>(intervalEnd) * graph_.cellCount() +
                           static_cast<std::int64_t>(vertex);
  const int id = static_cast<int>(nodes_.size());
  int& known = best_.insert(key, id);
  if (known != id) {
    if (nodes_[static_cast<std::size_t>(known)].arrival <= arrival) return;
    known = id;  // an earlier arrival in the same interval dominates: it can wait for the later
  }
  nodes_.push_back({vertex, arrival, intervalEnd, parent, false});
  open_.push_back({f, h, offset(vertex), id});
  std::push_heap(open_.begin(), open_.end(), expandsLater<OpenEntry, OpenEntry>);
}

SippResult Sipp::plan(const ReservationTable& table, const std::vector<int>& dist, int start,
                      int goal, int maxArrival, std::int64_t maxExpansions,
                      std::span<const Vec2> shape) {
  SippResult result;
  shape_ = shape;
  if (++search_ == 0) {  // wrapped: no stamp may look current
    std::fill(offsetSearch_.begin(), offsetSearch_.end(), 0U);
    search_ = 1;
  }
  nodes_.clear();
  open_.clear();
  best_.clear();
  const auto first = table.safeIntervalFrom(start, 0);
  if (dist[start] < 0 || !first || first->begin != 0) return result;
  // Staying at the goal for good is impossible before everyone else has passed it, so
  // f = max(t + distance, that time) is admissible, consistent, and prunes more than t + distance.
  const int earliestPark = table.lastPass(goal) + 1;
  const auto f = [&](int v, int t) { return std::max(t + dist[v], earliestPark); };
  if (f(start, 0) > maxArrival) return result;
  reach(start, 0, first->end, -1, f(start, 0), dist[start]);

  int reached = -1;
  while (!open_.empty() && result.expansions < maxExpansions) {
    std::pop_heap(open_.begin(), open_.end(), expandsLater<OpenEntry, OpenEntry>);
    const OpenEntry top = open_.back();
    open_.pop_back();
    Node& node = nodes_[static_cast<std::size_t>(top.node)];
    if (node.closed) continue;
    const std::int64_t key = static_cast<std::int64_t>(node.intervalEnd) * graph_.cellCount() +
                             static_cast<std::int64_t>(node.vertex);
    if (*best_.find(key) != top.node) continue;  // superseded by an earlier arrival
    node.closed = true;
    ++result.expansions;
    const Node here = node;  // reach() may reallocate nodes_
    if (here.vertex == goal && here.intervalEnd == ReservationTable::kNever) {
      reached = top.node;
      break;
    }
    // Leaving at any time up to the end of this interval; the last possible arrival is one later.
    const long long latest = static_cast<long long>(here.intervalEnd) + 1;
    for (int v : graph_.neighbours(here.vertex)) {
      const auto visit = [&](const SafeInterval& iv, int before) {
        const int fv = f(v, iv.begin);
        if (fv > maxArrival) return false;  // later intervals only arrive later
        // Waiting here until iv.begin - 1 is safe by the interval and v is free on arrival; a
        // head-on swap needs whoever leaves v then to enter here.vertex, which is only possible
        // when here.vertex's interval ends as we leave.
        const bool swap =
            before != -1 && iv.begin == latest && table.occupant(here.vertex, iv.begin) == before;
        if (!swap) reach(v, iv.begin, iv.end, top.node, fv, dist[v]);
        return true;
      };
      table.forEachSafeInterval(v, here.arrival + 1, latest, visit);
    }
  }
  if (reached == -1) return result;

  result.found = true;
  std::vector<int> chain;
  for (int k = reached; k != -1; k = nodes_[static_cast<std::size_t>(k)].parent) chain.push_back(k);
  std::reverse(chain.begin(), chain.end());
  for (int k : chain) {
    const Node& n = nodes_[static_cast<std::size_t>(k)];
    // Wait where the previous step left off, then step in at the arrival time.
    while (!result.path.empty() && static_cast<int>(result.path.size()) < n.arrival) {
      result.path.push_back(result.path.back());
    }
    result.path.push_back(n.vertex);
  }
  return result;
}

}  // namespace corca::mapf
