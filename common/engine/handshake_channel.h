// The in-process bus's channel for corridor handshake tokens (token_handshake.h; issue 21 item 1,
// docs/corridor-tokens.md, "How the tracker drives the handshake"). Every token published after
// step k is delivered at step k+1 to every other member of its corridor's group: a member asks
// for the corridors it takes part in, and only members publish a corridor's tokens. Kept apart
// from the state traffic so that a fault layer can act on it alone: deliver() is where a token
// goes from one sender to one receiver at one step.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "common/protocol/token_handshake.h"

namespace corca {

class HandshakeChannel {
 public:
  void publish(HandshakeToken token) { outbox_.push_back(std::move(token)); }
  // Makes last step's publications the deliverable set and clears the outbox.
  void advance();
  // The delivered tokens of `corridors` (ascending) that agent `self` hears: every member's but
  // its own, by corridor then sender.
  void deliver(std::int32_t self, std::span<const std::int32_t> corridors,
               std::vector<const HandshakeToken*>& out) const;
  // Every token delivered this step, sorted by corridor then agent: what a fault layer carries.
  std::span<const HandshakeToken> delivered() const { return delivered_; }

 private:
  std::vector<HandshakeToken> outbox_;
  std::vector<HandshakeToken> delivered_;  // sorted by corridor then agent
};

}  // namespace corca
