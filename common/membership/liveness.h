// Which peers discovery has reported gone, and since when. Under load a live peer can miss its
// lease and be rediscovered at its next announcement, so "gone" is a fact with a start time, and
// a peer is given up only once it has been gone for a while (RunMembership decides how long).
#pragma once

#include <map>

#include "common/membership/peer.h"

namespace corca::membership {

class Liveness {
 public:
  // A second report of a peer already gone keeps the first time: it has been gone since then.
  void gone(const PeerId& peer, Time now) { since_.emplace(peer, now); }
  void back(const PeerId& peer) { since_.erase(peer); }
  bool isGone(const PeerId& peer) const { return since_.count(peer) > 0; }
  // Gone, and for at least `settle` by `now`.
  bool goneFor(const PeerId& peer, Time now, Time settle) const {
    const auto at = since_.find(peer);
    return at != since_.end() && now - at->second >= settle;
  }

 private:
  std::map<PeerId, Time> since_;
};

}  // namespace corca::membership
