#include "common/engine/local_bus.h"

#include <algorithm>

namespace corca {

LocalBus::LocalBus(double width, double height, double deliveryRange)
    : range_(deliveryRange), index_(width, height, deliveryRange), fallback_(deliveryRange) {}

void LocalBus::publish(const AgentState& state) {
  outbox_.push_back(state);
}

void LocalBus::publish(const CorridorToken& token) {
  tokenOutbox_.push_back(token);
}

void LocalBus::deliverTokens(int corridor, std::vector<CorridorToken>& out) const {
  out.clear();
  if (corridor < 0 || tokens_.empty()) return;
  const auto first = std::lower_bound(tokens_.begin(), tokens_.end(), corridor,
                                      [](const CorridorToken& t, int c) { return t.corridor < c; });
  for (auto it = first; it != tokens_.end() && it->corridor == corridor; ++it) out.push_back(*it);
}

void LocalBus::advance() {
  tokens_.swap(tokenOutbox_);
  tokenOutbox_.clear();
  std::sort(tokens_.begin(), tokens_.end(), [](const CorridorToken& a, const CorridorToken& b) {
    return a.corridor != b.corridor ? a.corridor < b.corridor : a.agent < b.agent;
  });
  delivered_.swap(outbox_);
  outbox_.clear();
  std::stable_sort(delivered_.begin(), delivered_.end(),
                   [](const AgentState& a, const AgentState& b) { return a.id < b.id; });
  positions_.clear();
  for (const AgentState& s : delivered_) positions_.push_back(s.position);
  index_.rebuild(positions_);
  fallback_.advance(delivered_);
}

void LocalBus::deliver(const Vec2& position, int self, std::vector<const AgentState*>& out) {
  out.clear();
  index_.query(position, range_, -1, near_);
  std::sort(near_.begin(), near_.end());
  for (int slot : near_) {
    const AgentState& s = delivered_[static_cast<std::size_t>(slot)];
    if (s.id != self) out.push_back(&s);
  }
}

LocalBus busFor(const StaticWorld& world) {
  return LocalBus(world.grid.width() * world.grid.cellSize(),
                  world.grid.height() * world.grid.cellSize(), world.params.observationRange);
}

}  // namespace corca
