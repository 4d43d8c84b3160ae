#include "common/engine/fallback_bus.h"

#include <algorithm>

namespace corca {
namespace {

template <typename M>
void moveAll(std::vector<M>& from, std::vector<M>& to) {
  for (M& m : from) to.push_back(std::move(m));
  from.clear();
}

template <typename M>
void sortBySender(std::vector<M>& messages) {
  std::stable_sort(messages.begin(), messages.end(),
                   [](const M& a, const M& b) { return a.sender < b.sender; });
}

}  // namespace

template <typename M>
void FallbackBus::Addressed<M>::advance() {
  delivered.swap(outbox);
  outbox.clear();
  sortBySender(delivered);
  index.clear();
  for (std::size_t m = 0; m < delivered.size(); ++m)
    for (std::int32_t r : delivered[m].recipients)
      index.emplace_back(r, static_cast<std::int32_t>(m));
  std::sort(index.begin(), index.end());
  index.erase(std::unique(index.begin(), index.end()), index.end());
}

template <typename M>
void FallbackBus::Addressed<M>::deliver(std::int32_t self, std::vector<const M*>& out) const {
  out.clear();
  auto it = std::lower_bound(index.begin(), index.end(), std::make_pair(self, std::int32_t{-1}));
  for (; it != index.end() && it->first == self; ++it)
    out.push_back(&delivered[static_cast<std::size_t>(it->second)]);
}

void FallbackBus::publish(FallbackOutbox& outbox) {
  moveAll(outbox.requests, requestOutbox_);
  moveAll(outbox.joins, joins_.outbox);
  moveAll(outbox.plans, plans_.outbox);
  moveAll(outbox.progress, progress_.outbox);
}

void FallbackBus::advance(const std::vector<AgentState>& states) {
  requests_.swap(requestOutbox_);
  requestOutbox_.clear();
  sortBySender(requests_);
  requestFrom_.assign(requests_.size(), Vec2::Zero());
  requestKnown_.assign(requests_.size(), false);
  if (!requests_.empty()) {
    for (const AgentState& s : states) {
      for (std::size_t r = 0; r < requests_.size(); ++r) {
        if (requests_[r].sender != s.id) continue;
        requestFrom_[r] = s.position;
        requestKnown_[r] = true;
      }
    }
  }
  joins_.advance();
  plans_.advance();
  progress_.advance();
}

void FallbackBus::deliver(std::int32_t self, const Vec2& position, FallbackInbox& out) const {
  out.requests.clear();
  const double rangeSq = range_ * range_;
  for (std::size_t r = 0; r < requests_.size(); ++r)
    if (requestKnown_[r] && requests_[r].sender != self &&
        absSq(requestFrom_[r] - position) < rangeSq)
      out.requests.push_back(&requests_[r]);
  joins_.deliver(self, out.joins);
  plans_.deliver(self, out.plans);
  progress_.deliver(self, out.progress);
}

}  // namespace corca
