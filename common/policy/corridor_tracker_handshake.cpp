// CorridorTracker under the handshake (token_protocol handshake; issue 21 item 1, issue 22 item 3;
// docs/corridor-tokens.md, "How the tracker drives the handshake"). The tracker's phases drive
// the agent's corridor handshakes: a claim when approaching (dated as the step rule dates it; a
// re-dating is a new claim), the grant once the same-direction layer lets it ask and the group
// has acknowledged, entered() inside, release() on leaving, giving up a grant or parking, and
// leave() (kDone) once no traversal of its plan through the corridor is ahead.
#include <algorithm>

#include "common/policy/corridor_tracker.h"

namespace corca {

void CorridorTracker::useHandshakes(AgentHandshakes handshakes) {
  handshakes_ = std::move(handshakes);
  if (legs_.empty() || legs_.front().traversal.entersFromOutside) return;
  // Started inside: the plan's holder is inside from the start, one behind an agent of the other
  // direction claims dated -1 (fleet_plan.h), as the step rule has it.
  const Traversal& t = legs_.front().traversal;
  CorridorHandshake* h = handshakeOf(t.corridor);
  if (!h) return;
  const auto direction = static_cast<std::int8_t>(t.direction);
  if (startsBehind_)
    h->claim(direction, -1);
  else
    h->startInside(direction);
  h->describe(-1, !t.leavesToOutside, false);
}

CorridorHandshake* CorridorTracker::handshakeOf(int corridor) {
  return handshakes_ && corridor >= 0 ? handshakes_->of(corridor) : nullptr;
}

void CorridorTracker::syncClaim() {
  if (!handshakes_ || next_ >= legs_.size()) return;
  const Leg& leg = legs_[next_];
  CorridorHandshake* h = handshakeOf(leg.traversal.corridor);
  if (!h) return;
  const auto direction = static_cast<std::int8_t>(leg.traversal.direction);
  // Held for a traversal the other way (the plan's last one, before clearing out of its goal's
  // corridor): that grant is no use for this one, and keeping it would hold the corridor in one
  // direction while moving in the other.
  if ((h->status() == HandshakeStatus::kGranted || h->status() == HandshakeStatus::kInside) &&
      h->direction() != direction)
    h->release();
  const HandshakeStatus status = h->status();
  if (status != HandshakeStatus::kIdle && status != HandshakeStatus::kClaim) return;
  if (status == HandshakeStatus::kIdle || h->direction() != direction || h->date() != claimStep_)
    h->claim(direction, claimStep_);
  h->describe(leg.reach, !leg.traversal.leavesToOutside, false);
}

bool CorridorTracker::takeGrant() {
  if (next_ >= legs_.size()) return false;
  CorridorHandshake* h = handshakeOf(legs_[next_].traversal.corridor);
  // No group for the corridor: no other plan uses it.
  if (!h) return true;
  return h->tryEnter();
}

void CorridorTracker::holdInside() {
  if (next_ >= legs_.size()) return;
  CorridorHandshake* h = handshakeOf(legs_[next_].traversal.corridor);
  if (!h) return;
  if (h->status() == HandshakeStatus::kIdle || h->status() == HandshakeStatus::kClaim) {
    syncClaim();
    if (!h->tryEnter()) return;
    granted_ = true;
  }
  if (h->status() == HandshakeStatus::kGranted) h->entered();
}

void CorridorTracker::releaseHandshake(int corridor) {
  CorridorHandshake* h = handshakeOf(corridor);
  if (!h) return;
  const HandshakeStatus status = h->status();
  if (status == HandshakeStatus::kClaim || status == HandshakeStatus::kGranted ||
      status == HandshakeStatus::kInside)
    h->release();
}

void CorridorTracker::settleHandshakes() {
  const bool active = next_ < legs_.size() && phase_ != Phase::kIdle && phase_ != Phase::kDeferring;
  const int current = active ? legs_[next_].traversal.corridor : -1;
  // The corridor passed last may still be passed again (pushed back through it: a retrace).
  const std::size_t from = next_ > 0 ? next_ - 1 : 0;
  const bool parkedInGoalCorridor = holding_ && next_ >= legs_.size();
  for (const std::int32_t c : handshakes_->corridors()) {
    if (c != current) releaseHandshake(c);
    CorridorHandshake* h = handshakes_->of(c);
    if (h->status() != HandshakeStatus::kIdle) continue;
    const bool parked = parkedInGoalCorridor && c == goalCorridor_;
    h->describe(parked ? goalIndex_ : -1, parked, parked);
    const bool ahead =
        c == goalCorridor_ ||
        std::any_of(legs_.begin() + static_cast<std::ptrdiff_t>(std::min(from, legs_.size())),
                    legs_.end(), [&](const Leg& leg) { return leg.traversal.corridor == c; });
    if (!ahead) h->leave();
  }
}

}  // namespace corca
