// The -MAPF fallback's part of the in-process bus (docs/fallback-protocol.md): the two delivery
// rules the DDS runtime must reproduce. Messages published after step k are delivered at step
// k+1; each agent's deliveries come sorted by sender id, then the sender's message order.
//  - FallbackRequest: range-delivered, to every other agent strictly within `range` of the
//    position in the sender's AgentState published for the same step (the test AgentState
//    delivery uses); a request whose sender published no state is not delivered.
//  - FallbackJoin, FallbackPlan, FallbackProgress: addressed, to each id in `recipients`, at any
//    distance; an id listed twice receives the message once.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "common/protocol/fallback_messages.h"
#include "common/protocol/messages.h"

namespace corca {

class FallbackBus {
 public:
  explicit FallbackBus(double range) : range_(range) {}

  void publish(FallbackOutbox& outbox);  // moves the messages out of `outbox`
  // Makes the last step's publications deliverable; `states` are the AgentStates of that step.
  void advance(const std::vector<AgentState>& states);
  void deliver(std::int32_t self, const Vec2& position, FallbackInbox& out) const;

 private:
  // Addressed messages of one kind: the delivered set sorted by sender (stable) and, per
  // recipient, the indices of its messages in that order.
  template <typename M>
  struct Addressed {
    std::vector<M> outbox, delivered;
    std::vector<std::pair<std::int32_t, std::int32_t>> index;  // (recipient, message), sorted
    void advance();
    void deliver(std::int32_t self, std::vector<const M*>& out) const;
  };

  double range_;
  std::vector<FallbackRequest> requestOutbox_, requests_;
  std::vector<Vec2> requestFrom_;  // per delivered request: its sender's published position
  std::vector<bool> requestKnown_;
  Addressed<FallbackJoin> joins_;
  Addressed<FallbackPlan> plans_;
  Addressed<FallbackProgress> progress_;
};

}  // namespace corca
