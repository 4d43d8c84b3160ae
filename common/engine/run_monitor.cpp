#include "common/engine/run_monitor.h"

#include <algorithm>
#include <cmath>

namespace corca {
namespace {

// A hair of tolerance so that discs exactly touching (distance == 2r) are not contacts.
constexpr double kContactSlack = 1e-9;

std::uint64_t pairKey(std::uint32_t a, std::uint32_t b) {
  return (static_cast<std::uint64_t>(std::min(a, b)) << 32) | std::max(a, b);
}

// New episodes are contacts now that were not contacts one step earlier.
std::int64_t countNew(const std::vector<std::uint64_t>& now,
                      const std::vector<std::uint64_t>& before) {
  std::int64_t fresh = 0;
  auto it = before.begin();
  for (std::uint64_t k : now) {
    while (it != before.end() && *it < k) ++it;
    if (it == before.end() || *it != k) ++fresh;
  }
  return fresh;
}

}  // namespace

const char* stopReasonName(StopReason r) {
  switch (r) {
    case StopReason::kRunning:
      return "running";
    case StopReason::kSolved:
      return "solved";
    case StopReason::kArrivedWithCollisions:
      return "arrived_with_collisions";
    case StopReason::kStalled:
      return "stalled";
    case StopReason::kMaxSteps:
      return "max_steps";
  }
  return "unknown";
}

RunMonitor::RunMonitor(const Grid& grid, const Params& params, std::vector<Vec2> goals)
    : grid_(grid),
      params_(params),
      goals_(std::move(goals)),
      contacts_(grid.width() * grid.cellSize(), grid.height() * grid.cellSize(),
                std::max(2.0 * params.radius, grid.cellSize())),
      arrivalStep_(goals_.size()),
      atGoal_(goals_.size(), false) {}

void RunMonitor::useRadii(std::vector<double> radii) {
  radii_ = std::move(radii);
  largestRadius_ = 0.0;
  for (const double r : radii_) largestRadius_ = std::max(largestRadius_, r);
}

void RunMonitor::countAgentContacts(const std::vector<Vec2>& positions) {
  contacts_.rebuild(positions);
  scratchKeys_.clear();
  const double reach = 2.0 * params_.radius - kContactSlack;
  for (int i = 0; i < static_cast<int>(positions.size()); ++i) {
    const auto self = static_cast<std::size_t>(i);
    if (radii_.empty()) {
      contacts_.query(positions[self], reach, i, scratchNear_);
    } else {
      // Everyone within reach of the largest body, then each pair at the sum of its radii.
      contacts_.query(positions[self], radii_[self] + largestRadius_ - kContactSlack, i,
                      scratchNear_);
      std::erase_if(scratchNear_, [&](int j) {
        const double apart = radii_[self] + radii_[static_cast<std::size_t>(j)] - kContactSlack;
        return !(absSq(positions[static_cast<std::size_t>(j)] - positions[self]) < apart * apart);
      });
    }
    for (int j : scratchNear_)
      if (j > i)
        scratchKeys_.push_back(
            pairKey(static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j)));
  }
  std::sort(scratchKeys_.begin(), scratchKeys_.end());
  agentCollisions_ += countNew(scratchKeys_, agentPairsInContact_);
  agentPairsInContact_.swap(scratchKeys_);
}

void RunMonitor::countObstacleContacts(const std::vector<Vec2>& positions) {
  scratchKeys_.clear();
  for (std::size_t i = 0; i < positions.size(); ++i) {
    const double r = (radii_.empty() ? params_.radius : radii_[i]) - kContactSlack;
    const double rSq = r * r;
    const Vec2& p = positions[i];
    const Cell lo = grid_.cellAt(p - Vec2(r, r));
    const Cell hi = grid_.cellAt(p + Vec2(r, r));
    for (int y = lo.y; y <= hi.y; ++y) {
      for (int x = lo.x; x <= hi.x; ++x) {
        const Cell c{x, y};
        if (!grid_.blocked(c) || distSqPointBox(grid_.cellMin(c), grid_.cellMax(c), p) >= rSq)
          continue;
        // Cells off the map get one shared key per agent: the border is one wall.
        const std::uint32_t cellKey = grid_.inBounds(c)
                                          ? static_cast<std::uint32_t>(grid_.index(c))
                                          : static_cast<std::uint32_t>(grid_.cellCount());
        scratchKeys_.push_back((static_cast<std::uint64_t>(i) << 32) | cellKey);
      }
    }
  }
  std::sort(scratchKeys_.begin(), scratchKeys_.end());
  scratchKeys_.erase(std::unique(scratchKeys_.begin(), scratchKeys_.end()), scratchKeys_.end());
  obstacleCollisions_ += countNew(scratchKeys_, cellContacts_);
  cellContacts_.swap(scratchKeys_);
}

std::vector<int> RunMonitor::agentsInContact() const {
  std::vector<int> agents;
  for (const std::uint64_t key : agentPairsInContact_) {
    agents.push_back(static_cast<int>(key >> 32));
    agents.push_back(static_cast<int>(key & 0xffffffffu));
  }
  for (const std::uint64_t key : cellContacts_) agents.push_back(static_cast<int>(key >> 32));
  std::sort(agents.begin(), agents.end());
  agents.erase(std::unique(agents.begin(), agents.end()), agents.end());
  return agents;
}

void RunMonitor::observeTokens(const std::vector<CorridorToken>& tokens,
                               const std::vector<HandshakeToken>& handshakes) {
  scratchInside_.clear();
  for (const CorridorToken& t : tokens)
    if (t.status == TokenStatus::kEntered)
      scratchInside_.emplace_back(t.corridor, 1 << (t.direction & 1));
  for (const HandshakeToken& t : handshakes)
    if (t.status == HandshakeStatus::kGranted || t.status == HandshakeStatus::kInside)
      scratchInside_.emplace_back(t.corridor, 1 << (t.direction & 1));
  std::sort(scratchInside_.begin(), scratchInside_.end());
  for (std::size_t i = 0; i < scratchInside_.size();) {
    int bits = 0;
    std::size_t j = i;
    for (; j < scratchInside_.size() && scratchInside_[j].first == scratchInside_[i].first; ++j)
      bits |= scratchInside_[j].second;
    if (bits == 3) ++corridorConflicts_;
    i = j;
  }
}

void RunMonitor::observe(std::int64_t step, const std::vector<Vec2>& positions,
                         const std::vector<Vec2>& velocities) {
  lastStep_ = step;
  countAgentContacts(positions);
  countObstacleContacts(positions);

  const double tolSq = params_.goalTolerance * params_.goalTolerance;
  bool allParked = true;
  for (std::size_t i = 0; i < positions.size(); ++i) {
    atGoal_[i] = absSq(positions[i] - goals_[i]) < tolSq;
    if (!atGoal_[i]) {
      arrivalStep_[i].reset();
      allParked = false;
    } else if (!arrivalStep_[i]) {
      arrivalStep_[i] = step;
    }
  }

  double speedSum = 0.0;
  for (const Vec2& v : velocities) speedSum += v.norm();
  const double meanSpeed =
      velocities.empty() ? 0.0 : speedSum / static_cast<double>(velocities.size());
  speedWindow_.push_back(meanSpeed);
  speedWindowSum_ += meanSpeed;
  if (static_cast<int>(speedWindow_.size()) > params_.stallWindow) {
    speedWindowSum_ -= speedWindow_.front();
    speedWindow_.pop_front();
  }

  if (allParked) {
    stop_ = agentCollisions_ + obstacleCollisions_ == 0 ? StopReason::kSolved
                                                        : StopReason::kArrivedWithCollisions;
  } else if (static_cast<int>(speedWindow_.size()) == params_.stallWindow &&
             speedWindowSum_ / params_.stallWindow < params_.stallSpeed) {
    stop_ = StopReason::kStalled;
  } else if (step >= params_.maxSteps) {
    stop_ = StopReason::kMaxSteps;
  }
}

}  // namespace corca
