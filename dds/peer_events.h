// Discovery's news of the other processes' participants (gone, or found again), handed from Fast
// DDS's thread to the process's own loop, where the run protocol takes it: RunMembership in
// lock-step, WallMembership on the wall clock (common/membership).
#pragma once

#include <functional>
#include <mutex>
#include <utility>
#include <vector>

#include "common/membership/peer.h"
#include "dds/participant.h"
#include "dds/ready_roster.h"

namespace corca::dds {

class PeerEvents {
 public:
  // From now on every change `participant` reports is kept, dated by `now` (the caller's clock of
  // leases); `wakeup`, when given, is notified of each.
  void listen(Participant& participant, std::function<membership::Time()> now,
              Wakeup* wakeup = nullptr) {
    now_ = std::move(now);
    participant.onPeerChange(
        [this, wakeup](const eprosima::fastrtps::rtps::GuidPrefix_t& prefix, bool gone) {
          {
            std::lock_guard lock(mutex_);
            events_.push_back({peerOf(prefix), gone, now_()});
          }
          if (wakeup) wakeup->notify();
        });
  }

  // Hands every change kept since the last call to `protocol` (peerGone(peer, at), peerBack(peer)),
  // oldest first.
  template <class Protocol>
  void feed(Protocol& protocol) {
    std::vector<Event> events;
    {
      std::lock_guard lock(mutex_);
      events.swap(events_);
    }
    for (const Event& e : events) {
      if (e.gone)
        protocol.peerGone(e.peer, e.at);
      else
        protocol.peerBack(e.peer);
    }
  }

 private:
  struct Event {
    membership::PeerId peer;
    bool gone = false;
    membership::Time at = 0;
  };
  std::function<membership::Time()> now_;
  std::mutex mutex_;
  std::vector<Event> events_;  // not yet fed
};

}  // namespace corca::dds
