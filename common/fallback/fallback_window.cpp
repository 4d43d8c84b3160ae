#include "common/fallback/fallback_window.h"

#include <algorithm>
#include <cmath>
#include <deque>

namespace corca {
namespace {

// Route sampling step, in cells: fine enough that a sampled polyline visits every cell it
// crosses, corner cuts aside (a corner cell it misses is outside the window as well).
constexpr double kSampleStep = 0.1;

// Connected components of the free cells (-1 for blocked ones): a local goal must be reachable
// from its member's start or the instance has no solution.
std::vector<int> components(const Grid& g) {
  std::vector<int> label(static_cast<std::size_t>(g.cellCount()), -1);
  int next = 0;
  for (int i = 0; i < g.cellCount(); ++i) {
    if (label[static_cast<std::size_t>(i)] >= 0 || g.blocked(g.cellOf(i))) continue;
    std::deque<int> queue{i};
    label[static_cast<std::size_t>(i)] = next;
    while (!queue.empty()) {
      const Cell c = g.cellOf(queue.front());
      queue.pop_front();
      for (const Cell& d : kFourNeighbourOffsets) {
        const Cell n{c.x + d.x, c.y + d.y};
        if (g.blocked(n) || label[static_cast<std::size_t>(g.index(n))] >= 0) continue;
        label[static_cast<std::size_t>(g.index(n))] = next;
        queue.push_back(g.index(n));
      }
    }
    ++next;
  }
  return label;
}

}  // namespace

FallbackWindow windowAround(const Grid& map, const std::vector<Cell>& cells, int margin) {
  FallbackWindow w{cells.front(), cells.front()};
  for (const Cell& c : cells) {
    w.lo = Cell{std::min(w.lo.x, c.x), std::min(w.lo.y, c.y)};
    w.hi = Cell{std::max(w.hi.x, c.x), std::max(w.hi.y, c.y)};
  }
  w.lo = Cell{std::max(0, w.lo.x - margin), std::max(0, w.lo.y - margin)};
  w.hi =
      Cell{std::min(map.width() - 1, w.hi.x + margin), std::min(map.height() - 1, w.hi.y + margin)};
  return w;
}

WindowGrid windowGrid(const Grid& map, const FallbackWindow& window,
                      const std::vector<Cell>& obstacles) {
  const Cell lo{std::max(0, window.lo.x - 1), std::max(0, window.lo.y - 1)};
  const Cell hi{std::min(map.width() - 1, window.hi.x + 1),
                std::min(map.height() - 1, window.hi.y + 1)};
  const int width = hi.x - lo.x + 1;
  const int height = hi.y - lo.y + 1;
  std::vector<std::uint8_t> blocked(static_cast<std::size_t>(width) * height, 0);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      blocked[static_cast<std::size_t>(y) * width + x] = map.blocked({x + lo.x, y + lo.y}) ? 1 : 0;
  WindowGrid out{Grid(), lo};
  for (const Cell& c : obstacles) {
    const Cell l = out.toLocal(c);
    if (l.x >= 0 && l.y >= 0 && l.x < width && l.y < height)
      blocked[static_cast<std::size_t>(l.y) * width + l.x] = 1;
  }
  out.grid = Grid(width, height, std::move(blocked), map.cellSize());
  return out;
}

Cell routeExit(const Grid& map, const FallbackWindow& window, const Vec2& position,
               const std::vector<Vec2>& route) {
  Vec2 from = position;
  for (const Vec2& to : route) {
    const double length = (to - from).norm();
    const int samples =
        std::max(1, static_cast<int>(std::ceil(length / (kSampleStep * map.cellSize()))));
    for (int s = 1; s <= samples; ++s) {
      const Cell c = map.cellAt(from + (to - from) * (static_cast<double>(s) / samples));
      if (!window.contains(c)) return c;
    }
    from = to;
  }
  return map.cellAt(route.empty() ? position : route.back());
}

std::optional<std::vector<Cell>> distinctGoals(const WindowGrid& instance,
                                               const std::vector<Cell>& desired,
                                               const std::vector<Cell>& starts,
                                               const std::vector<int>& order) {
  const Grid& g = instance.grid;
  const std::vector<int> component = components(g);
  std::vector<bool> taken(static_cast<std::size_t>(g.cellCount()), false);
  std::vector<Cell> goals(desired.size());
  std::vector<int> seen(static_cast<std::size_t>(g.cellCount()), -1);
  for (int member : order) {
    const auto m = static_cast<std::size_t>(member);
    const int home = component[static_cast<std::size_t>(g.index(starts[m]))];
    const Cell start = instance.toLocal(desired[m]);
    if (!g.inBounds(start)) return std::nullopt;
    std::deque<Cell> queue{start};
    seen[static_cast<std::size_t>(g.index(start))] = member;
    std::optional<Cell> found;
    while (!queue.empty()) {
      const Cell c = queue.front();
      queue.pop_front();
      const auto ci = static_cast<std::size_t>(g.index(c));
      if (component[ci] == home && !taken[ci]) {
        found = c;
        break;
      }
      for (const Cell& d : kFourNeighbourOffsets) {
        const Cell n{c.x + d.x, c.y + d.y};
        if (!g.inBounds(n) || seen[static_cast<std::size_t>(g.index(n))] == member) continue;
        seen[static_cast<std::size_t>(g.index(n))] = member;
        queue.push_back(n);
      }
    }
    if (!found) return std::nullopt;
    taken[static_cast<std::size_t>(g.index(*found))] = true;
    goals[m] = instance.toMap(*found);
  }
  return goals;
}

}  // namespace corca
