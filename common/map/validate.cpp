#include "common/map/validate.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <deque>
#include <sstream>
#include <stdexcept>
#include <unordered_map>
#include <vector>

#include "common/map/input_error.h"

namespace corca {
namespace {

std::string baseName(const std::string& path) {
  const std::size_t slash = path.find_last_of("/\\");
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

std::string point(const Vec2& p) {
  std::ostringstream out;
  out << "(" << p.x() << ", " << p.y() << ")";
  return out.str();
}

std::string agentName(std::size_t i) {
  return "agent " + std::to_string(i);
}

// Errors about the scenario as a whole point at its first agent line, where the MovingAI header
// values were read from.
int headerLine(const Scenario& s) {
  return s.agents.empty() ? 0 : s.agents.front().sourceLine;
}

void checkPoint(const Grid& grid, const Scenario& scenario, std::size_t i, const Vec2& p,
                const char* what, double radius) {
  const int line = scenario.agents[i].sourceLine;
  const std::string prefix = agentName(i) + ": " + what + " " + point(p);
  const double s = grid.cellSize();
  if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || p.x() < 0.0 || p.y() < 0.0 ||
      p.x() >= grid.width() * s || p.y() >= grid.height() * s) {
    throw InputError(scenario.source, line, prefix + " is outside the map");
  }
  const Cell c = grid.cellAt(p);
  if (grid.blocked(c)) {
    throw InputError(
        scenario.source, line,
        prefix + " is on blocked cell (" + std::to_string(c.x) + ", " + std::to_string(c.y) + ")");
  }
  // Cells beyond the border count as blocked (grid.h), so this covers the border too. One ring
  // of outside cells is as close as the outside gets, hence the clamp (which also keeps a huge
  // radius from overflowing int).
  auto cellRange = [&](double v, int cells) {
    return static_cast<int>(std::clamp(std::floor(v / s), -1.0, static_cast<double>(cells)));
  };
  const int x0 = cellRange(p.x() - radius, grid.width());
  const int x1 = cellRange(p.x() + radius, grid.width());
  const int y0 = cellRange(p.y() - radius, grid.height());
  const int y1 = cellRange(p.y() + radius, grid.height());
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      const Cell b{x, y};
      if (!grid.blocked(b)) continue;
      if (distSqPointBox(grid.cellMin(b), grid.cellMax(b), p) < radius * radius) {
        const std::string obstacle =
            grid.inBounds(b) ? "blocked cell (" + std::to_string(x) + ", " + std::to_string(y) + ")"
                             : std::string("the map border");
        std::ostringstream r;
        r << radius;
        throw InputError(scenario.source, line,
                         prefix + " is closer than the radius " + r.str() + " to " + obstacle);
      }
    }
  }
}

// Buckets of side 2*radius: any pair closer than 2*radius lies in the same or adjacent buckets,
// so each point only meets a handful of candidates and 1000 agents stay cheap.
void checkSeparation(const Scenario& scenario, double radius, bool starts) {
  // An agent's own radius where the scenario gives one (corca's format): pairs keep the sum of
  // theirs apart, and buckets as wide as the largest pair's sum keep every close pair adjacent.
  double largest = radius;
  for (const AgentTask& a : scenario.agents) largest = std::max(largest, a.radius.value_or(radius));
  const double minDist = 2.0 * largest;
  // Buckets larger than 2*radius stay correct (only more candidates); the floor keeps bucket
  // indices in range for a tiny or zero radius.
  const double side = std::max(minDist, 1e-3);
  auto key = [](std::int64_t bx, std::int64_t by) {
    return (static_cast<std::uint64_t>(bx) << 32) ^ static_cast<std::uint64_t>(by & 0xffffffff);
  };
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> buckets;
  const char* what = starts ? "starts" : "goals";
  for (std::size_t i = 0; i < scenario.agents.size(); ++i) {
    const Vec2& p = starts ? scenario.agents[i].start : scenario.agents[i].goal;
    const auto bx = static_cast<std::int64_t>(std::floor(p.x() / side));
    const auto by = static_cast<std::int64_t>(std::floor(p.y() / side));
    constexpr std::size_t kNone = static_cast<std::size_t>(-1);
    std::size_t clash = kNone;
    for (std::int64_t dy = -1; dy <= 1; ++dy) {
      for (std::int64_t dx = -1; dx <= 1; ++dx) {
        auto it = buckets.find(key(bx + dx, by + dy));
        if (it == buckets.end()) continue;
        for (std::size_t j : it->second) {
          const Vec2& q = starts ? scenario.agents[j].start : scenario.agents[j].goal;
          // Identical points are duplicates even for radius 0: two agents cannot share a spot.
          const double apart = scenario.agents[i].radius.value_or(radius) +
                               scenario.agents[j].radius.value_or(radius);
          if ((p - q).squaredNorm() < apart * apart || p == q) clash = std::min(clash, j);
        }
      }
    }
    // The lowest clashing index is reported so the message does not depend on bucket order.
    if (clash != kNone) {
      const Vec2& q = starts ? scenario.agents[clash].start : scenario.agents[clash].goal;
      std::ostringstream msg;
      const std::optional<double> own = scenario.agents[i].radius;
      const std::optional<double> other = scenario.agents[clash].radius;
      msg << agentName(clash) << " (line " << scenario.agents[clash].sourceLine << ") and "
          << agentName(i) << " have " << what << " " << (p - q).norm() << " apart, closer than ";
      if (!own && !other)
        msg << "2*radius = " << minDist;
      else
        msg << "the sum of their radii = " << own.value_or(radius) + other.value_or(radius);
      throw InputError(scenario.source, scenario.agents[i].sourceLine, msg.str());
    }
    buckets[key(bx, by)].push_back(i);
  }
}

// 4-connected component of every free cell (-1 for blocked), by one BFS sweep over the grid.
std::vector<int> labelComponents(const Grid& grid) {
  std::vector<int> label(grid.cellCount(), -1);
  std::deque<int> queue;
  int next = 0;
  for (int start = 0; start < grid.cellCount(); ++start) {
    if (label[start] >= 0 || grid.blocked(grid.cellOf(start))) continue;
    label[start] = next;
    queue.push_back(start);
    while (!queue.empty()) {
      const Cell c = grid.cellOf(queue.front());
      queue.pop_front();
      for (const Cell& o : kFourNeighbourOffsets) {
        const Cell n{c.x + o.x, c.y + o.y};
        if (grid.blocked(n) || label[grid.index(n)] >= 0) continue;
        label[grid.index(n)] = next;
        queue.push_back(grid.index(n));
      }
    }
    ++next;
  }
  return label;
}

}  // namespace

Scenario takeFirstAgents(const Scenario& all, int agentCount) {
  if (agentCount <= 0) {
    throw InputError(all.source, 0,
                     "agent count must be positive, got " + std::to_string(agentCount));
  }
  if (static_cast<std::size_t>(agentCount) > all.agents.size()) {
    throw InputError(all.source, 0,
                     "asked for " + std::to_string(agentCount) + " agents but the scenario holds " +
                         std::to_string(all.agents.size()));
  }
  Scenario out = all;
  out.agents.resize(agentCount);
  return out;
}

void validateInstance(const Grid& grid, const Scenario& scenario, double radius,
                      const std::string& mapFileName) {
  if (!(radius >= 0.0) || !std::isfinite(radius)) {
    throw std::invalid_argument("validateInstance: radius must be finite and non-negative");
  }
  if (scenario.agents.empty()) {
    throw InputError(scenario.source, 0, "the scenario has no agents");
  }
  // Only base names are compared: the scenario names its map without a directory, and where the
  // map was loaded from says nothing about whether it is the right one.
  if (!mapFileName.empty() && baseName(scenario.mapName) != baseName(mapFileName)) {
    throw InputError(scenario.source, headerLine(scenario),
                     "the scenario is for map '" + scenario.mapName + "' but the map file is '" +
                         baseName(mapFileName) + "'");
  }
  if (scenario.mapWidth != grid.width() || scenario.mapHeight != grid.height()) {
    throw InputError(scenario.source, headerLine(scenario),
                     "the scenario is for a " + std::to_string(scenario.mapWidth) + "x" +
                         std::to_string(scenario.mapHeight) + " map but the map is " +
                         std::to_string(grid.width()) + "x" + std::to_string(grid.height()));
  }

  for (std::size_t i = 0; i < scenario.agents.size(); ++i) {
    const double own = scenario.agents[i].radius.value_or(radius);
    checkPoint(grid, scenario, i, scenario.agents[i].start, "start", own);
    checkPoint(grid, scenario, i, scenario.agents[i].goal, "goal", own);
  }
  checkSeparation(scenario, radius, true);
  checkSeparation(scenario, radius, false);

  const std::vector<int> label = labelComponents(grid);
  for (std::size_t i = 0; i < scenario.agents.size(); ++i) {
    const AgentTask& a = scenario.agents[i];
    if (label[grid.index(grid.cellAt(a.start))] != label[grid.index(grid.cellAt(a.goal))]) {
      throw InputError(scenario.source, a.sourceLine,
                       agentName(i) + ": goal " + point(a.goal) + " is unreachable from start " +
                           point(a.start) + " on the 4-connected grid");
    }
  }
}

}  // namespace corca
