#include "common/engine/local_bus.h"

#include <algorithm>

namespace corca {

LocalBus::LocalBus(double width, double height, double deliveryRange)
    : range_(deliveryRange), index_(width, height, deliveryRange), fallback_(deliveryRange) {}

void LocalBus::setFaults(const faults::FaultSpec& spec, double dt, double maxSpeed) {
  if (spec.none()) {
    faulty_.reset();
    return;
  }
  faulty_ = std::make_unique<FaultyDelivery>(spec, dt, maxSpeed);
}

void LocalBus::publish(const AgentState& state) {
  outbox_.push_back(state);
}

void LocalBus::publish(const CorridorToken& token) {
  tokenOutbox_.push_back(token);
}

std::span<const CorridorToken> LocalBus::tokensOf(int corridor) const {
  if (corridor < 0) return {};
  const auto byCorridor = [](const CorridorToken& a, const CorridorToken& b) {
    return a.corridor < b.corridor;
  };
  CorridorToken key;
  key.corridor = corridor;
  const auto [first, last] = std::equal_range(tokens_.begin(), tokens_.end(), key, byCorridor);
  return {first, last};
}

Grant LocalBus::evaluate(const CorridorToken& mine, std::int64_t step,
                         std::int64_t batchLimitSteps) const {
  if (mine.corridor < 0) return ClaimDigest().evaluate(mine, step, batchLimitSteps);
  if (faulty_) {
    const std::vector<CorridorToken> seen = faulty_->tokens(mine.agent, mine.corridor);
    return ClaimDigest(seen, mine.corridor).evaluate(mine, step, batchLimitSteps);
  }
  const auto c = static_cast<std::size_t>(mine.corridor);
  if (c >= digests_.size()) {
    digests_.resize(c + 1);
    digestRound_.resize(c + 1, 0);
  }
  if (digestRound_[c] != round_) {
    digests_[c] = ClaimDigest(tokensOf(mine.corridor), mine.corridor);
    digestRound_[c] = round_;
  }
  return digests_[c].evaluate(mine, step, batchLimitSteps);
}

void LocalBus::advance() {
  ++round_;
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
  // Every state of a round holds for the same step, the one about to be decided.
  handshakes_.advance();
  if (faulty_ && !delivered_.empty())
    faulty_->beginStep(delivered_.front().step, delivered_, tokens_, handshakes_.delivered());
}

void LocalBus::deliver(const Vec2& position, int self, std::vector<const AgentState*>& out) {
  if (faulty_) {
    faulty_->receive(self, position, fallback_);
    faulty_->states(self, position, range_, out);
    return;
  }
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
