// One agent's corridor handshakes (token_handshake.h), one per corridor of its plan, for a runtime
// to wire to its bus: tokens in, routed by corridor; loss verdicts to every one; every token to
// publish each cycle. The groups come from the plan (FleetPlan::dependencyGroups). Issue 21
// item 1, docs/corridor-tokens.md ("Under delay: the handshake").
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "common/protocol/token_handshake.h"

namespace corca {

class AgentHandshakes {
 public:
  // `groups[c][d]`: the agents crossing corridor c in direction d (FleetPlan::dependencyGroups);
  // the agent takes part in every corridor whose group has it, in either direction.
  AgentHandshakes(std::int32_t self, const std::vector<std::array<std::vector<int>, 2>>& groups);

  // The handshake of `corridor`, nullptr when the agent's plan does not use it.
  CorridorHandshake* of(std::int32_t corridor);
  const CorridorHandshake* of(std::int32_t corridor) const;
  // The corridors it takes part in, ascending.
  const std::vector<std::int32_t>& corridors() const { return corridors_; }

  // Routed to its corridor's handshake; ignored when the agent has none for it.
  void receive(const HandshakeToken& token);
  // A restarted agent: CorridorHandshake::startIncarnation for every corridor.
  void startIncarnation(std::uint32_t incarnation) {
    for (CorridorHandshake& h : handshakes_) h.startIncarnation(incarnation);
  }
  // The run's loss verdict on `agent`, for every corridor.
  void memberLost(std::int32_t agent);
  // This cycle's tokens, one per corridor, to send to that corridor's group (the agent's own
  // excepted). A corridor left for good (kDone) keeps publishing that: members that lost its
  // earlier tokens learn it from a later one.
  std::vector<HandshakeToken> publish();

 private:
  std::vector<std::int32_t> corridors_;
  std::vector<CorridorHandshake> handshakes_;  // in the order of corridors_
};

}  // namespace corca
