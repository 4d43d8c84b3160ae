// The in-process message bus: states published after step k are delivered at step k+1, and only
// to agents within reach (observation range), exactly what the DDS runtime delivers.
#pragma once

#include <memory>
#include <span>
#include <vector>

#include "common/engine/fallback_bus.h"
#include "common/engine/faulty_delivery.h"
#include "common/engine/handshake_channel.h"
#include "common/faults/fault_spec.h"
#include "common/orca/neighbour_grid.h"
#include "common/protocol/claim_digest.h"
#include "common/protocol/corridor_token.h"
#include "common/protocol/messages.h"
#include "common/world/static_world.h"

namespace corca {

class LocalBus final : public ClaimVerdicts {
 public:
  LocalBus(double width, double height, double deliveryRange);

  // From now on, agent-to-agent messages suffer `spec` in steps of `dt` (faulty_delivery.h);
  // a spec without faults leaves the bus as it is. Before the first advance().
  void setFaults(const faults::FaultSpec& spec, double dt, double maxSpeed);
  const FaultyDelivery* faults() const { return faulty_.get(); }

  // Makes last step's publications the deliverable set and clears the outbox.
  void advance();
  void publish(const AgentState& state);
  void publish(const CorridorToken& token);
  // Fallback messages (-MAPF variants); their delivery rules are in fallback_bus.h.
  void publish(FallbackOutbox& outbox) { fallback_.publish(outbox); }

  // States delivered to the agent at `position` with id `self`, in order of ids whatever the
  // order of publication (a DDS process publishes what arrives, as it arrives).
  void deliver(const Vec2& position, int self, std::vector<const AgentState*>& out);
  // Tokens of one corridor, whoever sent them: corridor traffic is not limited by distance.
  std::span<const CorridorToken> tokensOf(int corridor) const;
  // The rule on `mine.corridor`'s delivered tokens, from a digest gathered once per corridor and
  // step however many agents ask (claim_digest.h).
  Grant evaluate(const CorridorToken& mine, std::int64_t step,
                 std::int64_t batchLimitSteps) const override;
  std::optional<std::int8_t> clearingEnd(const CorridorToken& parked) const override {
    if (faulty_) return corca::clearingEnd(parked, faulty_->tokens(parked.agent, parked.corridor));
    return corca::clearingEnd(parked, tokensOf(parked.corridor));
  }
  void deliverFallback(int self, const Vec2& position, FallbackInbox& out) const {
    if (faulty_) {
      faulty_->receive(self, position, fallback_);
      faulty_->fallback(self, out);
      return;
    }
    fallback_.deliver(self, position, out);
  }
  // Corridor handshake tokens (token_protocol handshake): to every other member of the group of
  // their corridor, at the next step (handshake_channel.h).
  void publish(HandshakeToken token) { handshakes_.publish(std::move(token)); }
  void deliverHandshakes(std::int32_t self, std::span<const std::int32_t> corridors,
                         std::vector<const HandshakeToken*>& out) const {
    // Under faults they ride in their sender's packet; deliver() offered this step's packets.
    if (faulty_)
      faulty_->handshakes(self, corridors, out);
    else
      handshakes_.deliver(self, corridors, out);
  }

 private:
  double range_;
  std::vector<AgentState> outbox_;
  std::vector<AgentState> delivered_;
  std::vector<CorridorToken> tokenOutbox_;
  std::vector<CorridorToken> tokens_;  // delivered, sorted by corridor then agent
  // Digests of tokens_ per corridor id, gathered on first use after each advance(): a cache,
  // hence mutable; a bus serves one thread.
  mutable std::vector<ClaimDigest> digests_;
  mutable std::vector<std::uint64_t> digestRound_;
  std::uint64_t round_ = 1;  // advance() calls, plus one: 0 marks a digest never gathered
  std::vector<Vec2> positions_;
  NeighbourGrid index_;
  std::vector<int> near_;
  FallbackBus fallback_;
  // Set only under faults; a pointer so that the const questions (evaluate, deliverFallback) can
  // offer a receiver its step's packets the first time it asks.
  std::unique_ptr<FaultyDelivery> faulty_;
  HandshakeChannel handshakes_;
};

// The bus of a run on `world`: states reach agents within the observation range.
LocalBus busFor(const StaticWorld& world);

}  // namespace corca
