#include "common/protocol/token_handshake.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

namespace corca {

CorridorHandshake::CorridorHandshake(std::int32_t self, std::int32_t corridor,
                                     std::vector<std::int32_t> group)
    : self_(self), corridor_(corridor) {
  if (self < 0) throw std::invalid_argument("CorridorHandshake: agent id " + std::to_string(self));
  std::sort(group.begin(), group.end());
  group.erase(std::unique(group.begin(), group.end()), group.end());
  for (const std::int32_t agent : group)
    if (agent != self) {
      Member m;
      m.agent = agent;
      members_.push_back(std::move(m));
    }
}

CorridorHandshake::Member* CorridorHandshake::find(std::int32_t agent) {
  const auto it = std::lower_bound(members_.begin(), members_.end(), agent,
                                   [](const Member& m, std::int32_t a) { return m.agent < a; });
  return it != members_.end() && it->agent == agent ? &*it : nullptr;
}

const CorridorHandshake::Member* CorridorHandshake::find(std::int32_t agent) const {
  return const_cast<CorridorHandshake*>(this)->find(agent);
}

void CorridorHandshake::startInside(std::int8_t direction) {
  if (version_ != 0 || seq_ != 0)
    throw std::logic_error("CorridorHandshake::startInside after the handshake began");
  seq_ = 1;
  direction_ = direction;
  date_ = -1;
  status_ = HandshakeStatus::kInside;
}

void CorridorHandshake::startIncarnation(std::uint32_t incarnation) {
  if (version_ != 0 || seq_ != 0)
    throw std::logic_error("CorridorHandshake::startIncarnation after the handshake began");
  version_ = static_cast<std::uint64_t>(incarnation) << 32;
  seq_ = static_cast<std::int64_t>(version_);
}

void CorridorHandshake::claim(std::int8_t direction, std::int64_t date) {
  if (status_ == HandshakeStatus::kDone)
    throw std::logic_error("CorridorHandshake::claim after leave (agent " + std::to_string(self_) +
                           ", corridor " + std::to_string(corridor_) + ")");
  if (status_ == HandshakeStatus::kGranted || status_ == HandshakeStatus::kInside)
    throw std::logic_error("CorridorHandshake::claim while granted or inside (agent " +
                           std::to_string(self_) + ", corridor " + std::to_string(corridor_) + ")");
  ++seq_;
  direction_ = direction;
  date_ = date;
  status_ = HandshakeStatus::kClaim;
}

bool CorridorHandshake::acksMine(const Member& m) const {
  if (!m.newest) return false;
  const std::vector<HandshakeAck>& acks = m.newest->acks;
  const auto it =
      std::lower_bound(acks.begin(), acks.end(), self_,
                       [](const HandshakeAck& a, std::int32_t x) { return a.agent < x; });
  return it != acks.end() && it->agent == self_ && it->seq == seq_;
}

bool CorridorHandshake::boundBy(const Member& m) const {
  if (m.promisedSeq == 0 || m.promisedDirection == direction_) return false;
  // Two opposite claimants that promised each other would wait for each other for good; the
  // earlier of the two passes over its promise, and the later one, bound by its own, waits.
  return !(acksMine(m) && claimPrecedes(date_, self_, m.promisedDate, m.agent));
}

bool CorridorHandshake::tryEnter() {
  if (status_ == HandshakeStatus::kGranted || status_ == HandshakeStatus::kInside) return true;
  if (status_ != HandshakeStatus::kClaim) return false;
  for (const Member& m : members_) {
    if (m.lost) continue;
    if (!acksMine(m) || boundBy(m)) return false;
  }
  status_ = HandshakeStatus::kGranted;
  return true;
}

void CorridorHandshake::entered() {
  if (status_ == HandshakeStatus::kInside) return;
  if (status_ != HandshakeStatus::kGranted)
    throw std::logic_error("CorridorHandshake::entered without a grant (agent " +
                           std::to_string(self_) + ", corridor " + std::to_string(corridor_) + ")");
  status_ = HandshakeStatus::kInside;
}

void CorridorHandshake::release() {
  if (status_ != HandshakeStatus::kDone) status_ = HandshakeStatus::kIdle;
}

void CorridorHandshake::leave() {
  if (status_ == HandshakeStatus::kGranted || status_ == HandshakeStatus::kInside)
    throw std::logic_error("CorridorHandshake::leave while granted or inside (agent " +
                           std::to_string(self_) + ", corridor " + std::to_string(corridor_) + ")");
  status_ = HandshakeStatus::kDone;
}

void CorridorHandshake::receive(const HandshakeToken& token) {
  if (token.corridor != corridor_ || token.agent == self_) return;
  Member* m = find(token.agent);
  if (!m || m->lost) return;
  if (m->newest && m->newest->version >= token.version) return;  // a duplicate or a stale copy
  if (token.status == HandshakeStatus::kDone) {
    memberLost(token.agent);
    return;
  }
  // Of the acknowledgements only this member's own claim's is ever read: kept alone, a group of a
  // hundred costs no hundred-fold copy per token.
  HandshakeToken& kept = m->newest.emplace();
  kept.agent = token.agent;
  kept.corridor = token.corridor;
  kept.version = token.version;
  kept.seq = token.seq;
  kept.status = token.status;
  kept.direction = token.direction;
  kept.date = token.date;
  kept.reach = token.reach;
  kept.stops = token.stops;
  kept.parked = token.parked;
  const auto mine =
      std::lower_bound(token.acks.begin(), token.acks.end(), self_,
                       [](const HandshakeAck& a, std::int32_t x) { return a.agent < x; });
  if (mine != token.acks.end() && mine->agent == self_) kept.acks.push_back(*mine);
  // Seqs only grow with versions, so a newer token with another seq, or idle, releases the claim
  // promised to.
  if (m->promisedSeq != 0 &&
      (token.seq != m->promisedSeq || token.status == HandshakeStatus::kIdle))
    m->promisedSeq = 0;
}

void CorridorHandshake::memberLost(std::int32_t agent) {
  Member* m = find(agent);
  if (!m) return;
  m->lost = true;
  m->newest.reset();
  m->promisedSeq = 0;
}

bool CorridorHandshake::wouldAck(const Member& m) const {
  if (!m.newest || m.newest->status == HandshakeStatus::kIdle) return false;
  if (m.promisedSeq == m.newest->seq) return false;  // acknowledged already
  if (status_ == HandshakeStatus::kIdle || m.newest->direction == direction_) return true;
  // An opposite claim: never while granted or inside (the promise says it is not), and while
  // claiming only one that precedes this member's own claim, which goes first.
  if (status_ != HandshakeStatus::kClaim) return false;
  return claimPrecedes(m.newest->date, m.agent, date_, self_);
}

HandshakeToken CorridorHandshake::publish() {
  HandshakeToken t;
  t.agent = self_;
  t.corridor = corridor_;
  t.version = ++version_;
  t.seq = seq_;
  t.status = status_;
  t.direction = direction_;
  t.date = date_;
  t.reach = reach_;
  t.stops = stops_;
  t.parked = parked_;
  if (status_ == HandshakeStatus::kDone) return t;  // acknowledges nothing: nobody asks it
  for (Member& m : members_) {
    if (m.lost) continue;
    if (wouldAck(m)) {
      m.promisedSeq = m.newest->seq;
      m.promisedDirection = m.newest->direction;
      m.promisedDate = m.newest->date;
    }
    if (m.promisedSeq != 0) t.acks.push_back(HandshakeAck{m.agent, m.promisedSeq});
  }
  return t;
}

const HandshakeToken* CorridorHandshake::newestOf(std::int32_t agent) const {
  const Member* m = find(agent);
  return m && m->newest ? &*m->newest : nullptr;
}

std::optional<CorridorHandshake::Blocker> CorridorHandshake::blocker() const {
  if (status_ != HandshakeStatus::kClaim) return std::nullopt;
  for (const Member& m : members_) {
    if (m.lost) continue;
    if (!acksMine(m)) return Blocker{m.agent, false};
    if (boundBy(m)) return Blocker{m.agent, true};
  }
  return std::nullopt;
}

}  // namespace corca
