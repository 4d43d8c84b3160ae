#include "common/engine/faulty_delivery.h"

#include <algorithm>

#include "common/engine/fallback_bus.h"

namespace corca {
namespace {

template <typename M>
void keepFrom(const std::vector<const M*>& delivered, std::int32_t sender, std::vector<M>& out) {
  for (const M* m : delivered)
    if (m->sender == sender) out.push_back(*m);
}

template <typename M>
void append(std::vector<M>& from, std::vector<M>& to) {
  for (M& m : from) to.push_back(std::move(m));
}

template <typename M>
void pointTo(const std::vector<M>& messages, std::vector<const M*>& out) {
  out.clear();
  for (const M& m : messages) out.push_back(&m);
}

}  // namespace

FaultyDelivery::FaultyDelivery(faults::FaultSpec spec, double dt, double maxSpeed)
    : model_(std::move(spec)), dt_(dt), rule_{0.0, maxSpeed, 0.0}, line_(dt) {}

void FaultyDelivery::beginStep(std::int64_t step, std::span<const AgentState> states,
                               std::span<const CorridorToken> tokens,
                               std::span<const HandshakeToken> handshakes) {
  step_ = step;
  sent_.assign(states.begin(), states.end());
  std::stable_sort(sent_.begin(), sent_.end(),
                   [](const AgentState& a, const AgentState& b) { return a.id < b.id; });
  token_.clear();
  for (const CorridorToken& t : tokens) token_.insert_or_assign(t.agent, t);
  handshake_.clear();
  for (const HandshakeToken& t : handshakes) handshake_[t.agent].push_back(t);
}

FaultyDelivery::Receiver& FaultyDelivery::receiver(std::int32_t self) {
  auto it = receivers_.find(self);
  if (it == receivers_.end()) it = receivers_.emplace(self, Receiver(rule_)).first;
  return it->second;
}

void FaultyDelivery::receive(std::int32_t self, const Vec2& position, const FallbackBus& fallback) {
  Receiver& r = receiver(self);
  if (r.offered == step_) return;
  r.offered = step_;
  const std::int64_t sent = step_ - 1;
  const double sentTime = static_cast<double>(sent) * dt_;
  FallbackInbox fb;
  fallback.deliver(self, position, fb);
  for (const AgentState& s : sent_) {
    if (s.id == self) continue;
    const faults::Fate fate = model_.fate(s.id, self, sent, sentTime);
    if (fate.lost()) continue;
    Packet p;
    p.state = s;
    if (const auto t = token_.find(s.id); t != token_.end()) p.token = t->second;
    if (const auto h = handshake_.find(s.id); h != handshake_.end()) p.handshakes = h->second;
    keepFrom(fb.requests, s.id, p.fallback.requests);
    keepFrom(fb.joins, s.id, p.fallback.joins);
    keepFrom(fb.plans, s.id, p.fallback.plans);
    keepFrom(fb.progress, s.id, p.fallback.progress);
    line_.send(s.id, self, sent, fate, p);
  }
  arrivals_.clear();
  line_.take(self, step_, arrivals_);
  r.inbox = FallbackOutbox{};
  r.handshakes.clear();
  const double now = static_cast<double>(step_) * dt_;
  for (auto& a : arrivals_) {
    Packet& p = a.message;
    r.memory.hear(p.state, static_cast<double>(p.state.step) * dt_, now);
    auto known = r.tokens.find(a.sender);
    if (known == r.tokens.end())
      r.tokens.emplace(a.sender, std::make_pair(a.sentStep, p.token));
    else if (a.sentStep > known->second.first)
      known->second = {a.sentStep, p.token};
    append(p.fallback.requests, r.inbox.requests);
    append(p.fallback.joins, r.inbox.joins);
    append(p.fallback.plans, r.inbox.plans);
    append(p.fallback.progress, r.inbox.progress);
    r.handshakes.insert(r.handshakes.end(), p.handshakes.begin(), p.handshakes.end());
  }
}

void FaultyDelivery::handshakes(std::int32_t self, std::span<const std::int32_t> corridors,
                                std::vector<const HandshakeToken*>& out) const {
  out.clear();
  const auto r = receivers_.find(self);
  if (r == receivers_.end()) return;
  for (const HandshakeToken& t : r->second.handshakes)
    if (t.agent != self && std::binary_search(corridors.begin(), corridors.end(), t.corridor))
      out.push_back(&t);
}

void FaultyDelivery::states(std::int32_t self, const Vec2& position, double range,
                            std::vector<const AgentState*>& out) {
  out.clear();
  Receiver& r = receiver(self);
  for (const AgentState& s : r.memory.view(static_cast<double>(step_) * dt_, self, 1)) {
    const double reach = range + s.uncertainty;
    if (absSq(s.position - position) < reach * reach) out.push_back(&s);
  }
}

std::vector<CorridorToken> FaultyDelivery::tokens(std::int32_t self, int corridor) const {
  std::vector<CorridorToken> out;
  if (const auto own = token_.find(self); own != token_.end() && own->second.corridor == corridor)
    out.push_back(own->second);
  if (const auto r = receivers_.find(self); r != receivers_.end()) {
    for (const auto& [sender, heard] : r->second.tokens)
      if (heard.second && heard.second->corridor == corridor) out.push_back(*heard.second);
  }
  std::sort(out.begin(), out.end(),
            [](const CorridorToken& a, const CorridorToken& b) { return a.agent < b.agent; });
  return out;
}

void FaultyDelivery::fallback(std::int32_t self, FallbackInbox& out) const {
  const auto r = receivers_.find(self);
  if (r == receivers_.end() || r->second.offered != step_) {
    out = FallbackInbox{};
    return;
  }
  const FallbackOutbox& in = r->second.inbox;
  pointTo(in.requests, out.requests);
  pointTo(in.joins, out.joins);
  pointTo(in.plans, out.plans);
  pointTo(in.progress, out.progress);
}

}  // namespace corca
