#include "common/engine/audience.h"

#include <algorithm>

#include "common/config/behaviour.h"

namespace corca {
namespace {

// Covers rounding in the tick's single-precision positions and in |v| <= maxSpeed.
constexpr double kSlack = 0.05;

const std::vector<std::int32_t> kNobody;

}  // namespace

AgentSet AgentSet::fromWords(std::vector<std::uint64_t> words) {
  AgentSet s;
  s.words_ = std::move(words);
  return s;
}

void AgentSet::insert(std::int32_t id) {
  const auto word = static_cast<std::size_t>(id) / 64;
  if (id < 0 || word >= words_.size()) return;
  words_[word] |= std::uint64_t{1} << (static_cast<unsigned>(id) % 64);
}

void AgentSet::erase(std::int32_t first, std::int32_t count) {
  for (std::int32_t id = std::max(first, 0); id < first + count; ++id) {
    const auto word = static_cast<std::size_t>(id) / 64;
    if (word >= words_.size()) return;
    words_[word] &= ~(std::uint64_t{1} << (static_cast<unsigned>(id) % 64));
  }
}

bool AgentSet::contains(std::int32_t id) const {
  const auto word = static_cast<std::size_t>(id) / 64;
  return id >= 0 && word < words_.size() &&
         ((words_[word] >> (static_cast<unsigned>(id) % 64)) & 1U) != 0;
}

bool AgentSet::intersects(std::int32_t first, std::int32_t count) const {
  if (count <= 0) return false;
  const std::int64_t lo = std::max<std::int64_t>(first, 0);
  const std::int64_t hi = std::min<std::int64_t>(std::int64_t{first} + count,
                                                 static_cast<std::int64_t>(words_.size()) * 64);
  for (std::int64_t id = lo; id < hi;) {
    const auto word = static_cast<std::size_t>(id / 64);
    const unsigned bit = static_cast<unsigned>(id % 64);
    const std::int64_t inWord = std::min<std::int64_t>(64 - bit, hi - id);
    const std::uint64_t mask =
        (inWord == 64 ? ~std::uint64_t{0} : ((std::uint64_t{1} << inWord) - 1)) << bit;
    if ((words_[word] & mask) != 0) return true;
    id += inWord;
  }
  return false;
}

bool AgentSet::empty() const {
  return std::all_of(words_.begin(), words_.end(), [](std::uint64_t w) { return w == 0; });
}

AddressBook::AddressBook(const Params& params, const FleetPlan& plan)
    : reach_(params.observationRange + fastestSpeed(plan.bodies, params) * params.dt + kSlack) {
  const bool tokens = behaviourOf(params.algorithm).dependencies;
  for (std::size_t i = 0; tokens && i < plan.agents.size(); ++i) {
    for (const Traversal& t : plan.agents[i].traversals) {
      if (t.corridor < 0) continue;
      const auto c = static_cast<std::size_t>(t.corridor);
      if (users_.size() <= c) users_.resize(c + 1);
      auto& users = users_[c];
      if (users.empty() || users.back() != static_cast<std::int32_t>(i))
        users.push_back(static_cast<std::int32_t>(i));
    }
  }
}

void AddressBook::addRecipients(const FallbackOutbox& outbox, AgentSet& out) {
  for (const FallbackJoin& m : outbox.joins)
    for (std::int32_t id : m.recipients) out.insert(id);
  for (const FallbackPlan& m : outbox.plans)
    for (std::int32_t id : m.recipients) out.insert(id);
  for (const FallbackProgress& m : outbox.progress)
    for (std::int32_t id : m.recipients) out.insert(id);
}

const std::vector<std::int32_t>& AddressBook::corridorUsers(int corridor) const {
  if (corridor < 0 || static_cast<std::size_t>(corridor) >= users_.size()) return kNobody;
  return users_[static_cast<std::size_t>(corridor)];
}

void AddressBook::address(const Vec2& position, const CorridorToken* token,
                          const std::vector<Vec2>& lastPositions, AgentSet& out) const {
  const double reachSq = reach_ * reach_;
  for (std::size_t j = 0; j < lastPositions.size(); ++j)
    if (absSq(lastPositions[j] - position) < reachSq) out.insert(static_cast<std::int32_t>(j));
  if (token)
    for (std::int32_t user : corridorUsers(token->corridor)) out.insert(user);
}

void AddressBook::addressWithin(const Vec2& position, const CorridorToken* token,
                                const std::vector<Vec2>& positions,
                                const std::vector<double>& slack, AgentSet& out) const {
  for (std::size_t j = 0; j < positions.size(); ++j) {
    const double reach = reach_ + (j < slack.size() ? slack[j] : 0.0);
    if (absSq(positions[j] - position) < reach * reach) out.insert(static_cast<std::int32_t>(j));
  }
  if (token)
    for (std::int32_t user : corridorUsers(token->corridor)) out.insert(user);
}

}  // namespace corca
