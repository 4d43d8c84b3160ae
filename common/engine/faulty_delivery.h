// The local bus under network faults (issue 22, items 2 and 3, in steps): what each receiver
// hears of the others when messages are delayed, lost, duplicated, reordered or cut off by a
// partition (common/faults). Everything one agent publishes in a step (its state, its corridor
// token, its -MAPF fallback messages to that receiver) travels as one packet with one fate,
// drawn by (sender, receiver, step) and so the same in-process and in a lock-step DDS agent
// process whatever the order of the questions. Under faults every state is offered to every
// agent (the network knows no ranges; the fate decides), and a receiver keeps:
//  - the newest state of each sender (by the step it holds for), aged as NeighbourMemory ages a
//    wall-clock state: exact in the step it holds for, older than that standing still with its
//    disc grown by max speed times its age (docs/resilience.md); never forgotten, so a sender
//    cut off by a partition is a disc growing at max speed;
//  - the token of each sender's newest packet (none when it published none: release);
//  - the fallback messages as they arrive, each copy once.
// Its own messages an agent knows without the network. Pure: steps are numbers.
#pragma once

#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <span>
#include <vector>

#include "common/faults/delay_line.h"
#include "common/faults/fault_model.h"
#include "common/protocol/corridor_token.h"
#include "common/protocol/fallback_messages.h"
#include "common/protocol/messages.h"
#include "common/protocol/token_handshake.h"
#include "common/realtime/neighbour_memory.h"

namespace corca {

class FallbackBus;

class FaultyDelivery {
 public:
  FaultyDelivery(faults::FaultSpec spec, double dt, double maxSpeed);

  // A new step: `states` and `tokens` (sorted by corridor, then agent) were sent in the step
  // before `step` and are what the fault-free bus delivers at `step`.
  // `handshakes`: the step's corridor handshake tokens, which ride in their sender's packet.
  void beginStep(std::int64_t step, std::span<const AgentState> states,
                 std::span<const CorridorToken> tokens,
                 std::span<const HandshakeToken> handshakes = {});

  // Offers this step's publications to agent `self` at `position` (once per step, however often
  // it is asked) and delivers what is due: afterwards states(), tokens() and fallback() answer
  // for `self`. `fallback` is the fault-free fallback bus of the step, whose messages to `self`
  // ride in the packets.
  void receive(std::int32_t self, const Vec2& position, const FallbackBus& fallback);

  // The states `self` knows, aged to this step, within `range` (plus what a state's disc may
  // have grown) of `position`, in order of ids.
  void states(std::int32_t self, const Vec2& position, double range,
              std::vector<const AgentState*>& out);
  // The tokens `self` knows for `corridor` (its own as published), sorted by agent.
  std::vector<CorridorToken> tokens(std::int32_t self, int corridor) const;
  // The fallback messages delivered to `self` at this step.
  void fallback(std::int32_t self, FallbackInbox& out) const;
  // The handshake tokens of `corridors` (ascending) delivered to `self` at this step, however
  // late, duplicated or out of order (each handshake keeps the newest of every sender).
  void handshakes(std::int32_t self, std::span<const std::int32_t> corridors,
                  std::vector<const HandshakeToken*>& out) const;

  const faults::FaultModel& model() const { return model_; }

 private:
  struct Packet {
    AgentState state;
    std::optional<CorridorToken> token;
    FallbackOutbox fallback;                 // the sender's fallback messages to this receiver
    std::vector<HandshakeToken> handshakes;  // every corridor handshake token it published
  };
  struct Receiver {
    explicit Receiver(const AgingRule& rule) : memory(rule) {}
    NeighbourMemory memory;
    // Per sender: the sent step of the newest packet heard and the token it carried.
    std::map<std::int32_t, std::pair<std::int64_t, std::optional<CorridorToken>>> tokens;
    FallbackOutbox inbox;                                             // delivered at step `offered`
    std::vector<HandshakeToken> handshakes;                           // likewise
    std::int64_t offered = std::numeric_limits<std::int64_t>::min();  // the step last offered
  };
  Receiver& receiver(std::int32_t self);

  faults::FaultModel model_;
  double dt_;
  AgingRule rule_;
  std::int64_t step_ = 0;
  std::vector<AgentState> sent_;                 // the step's states, by id
  std::map<std::int32_t, CorridorToken> token_;  // the step's token of each sender
  std::map<std::int32_t, std::vector<HandshakeToken>> handshake_;  // and its handshake tokens
  faults::DelayLine<Packet> line_;
  std::map<std::int32_t, Receiver> receivers_;
  std::vector<faults::DelayLine<Packet>::Arrival> arrivals_;
};

}  // namespace corca
