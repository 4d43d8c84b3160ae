#include "common/realtime/neighbour_memory.h"

#include <algorithm>

namespace corca {

NeighbourMemory::Heard NeighbourMemory::hear(const AgentState& state, double time, double now,
                                             bool withCommand) {
  const auto it = heard_.find(state.id);
  if (it != heard_.end() && (time <= it->second.time || it->second.lostAt >= 0.0))
    return Heard::kOlder;
  Entry e{state, time, withCommand, 0.0};
  Heard heard = Heard::kKept;
  if (time > now + rule_.clockSkew) {
    // Its clock is off by more than the bound: its time says nothing about how old it is.
    // Dated now, it grows from the moment it was heard by the offset beyond the bound.
    e.offset = time - now - rule_.clockSkew;
    e.time = now;
    heard = Heard::kClockAhead;
  }
  heard_[state.id] = e;
  return heard;
}

const std::vector<AgentState>& NeighbourMemory::view(double now, std::int32_t first,
                                                     std::int32_t count) {
  view_.clear();
  ages_.clear();
  largest_ = 0.0;
  for (const auto& [id, e] : heard_) {
    if (id >= first && id < first + count) continue;
    const double age = std::max(0.0, (e.lostAt >= 0.0 ? std::min(now, e.lostAt) : now) - e.time);
    AgentState s = e.state;
    double unknown = age + rule_.clockSkew + e.offset;  // time it may have moved unseen
    if (e.withCommand) {
      const double held = std::min(age, rule_.period);
      s.position += s.velocity * held;
      unknown = std::max(0.0, age - rule_.period) + rule_.clockSkew + e.offset;
      if (age > rule_.period) s.velocity = Vec2::Zero();
    } else {
      s.velocity = Vec2::Zero();
    }
    s.uncertainty = rule_.maxSpeed * unknown;
    largest_ = std::max(largest_, s.uncertainty);
    view_.push_back(s);
    ages_.push_back(age);
  }
  return view_;
}

void NeighbourMemory::lose(std::int32_t id, double now, std::optional<Vec2> where) {
  auto it = heard_.find(id);
  if (it != heard_.end() && it->second.lostAt >= 0.0) return;
  if (where) {
    Entry e;
    if (it != heard_.end()) e.state = it->second.state;
    e.state.id = id;
    e.state.position = *where;
    e.state.velocity = Vec2::Zero();
    e.time = now;
    e.withCommand = false;
    e.lostAt = now;
    heard_[id] = e;
    return;
  }
  if (it != heard_.end()) it->second.lostAt = now;
}

}  // namespace corca
