#include "common/protocol/handshake_layer.h"

namespace corca {

std::optional<CorridorToken> asCorridorToken(const HandshakeToken& t) {
  CorridorToken c;
  c.agent = t.agent;
  c.corridor = t.corridor;
  c.direction = t.direction;
  c.claimStep = t.date;
  c.reach = t.reach;
  c.stops = t.stops;
  switch (t.status) {
    case HandshakeStatus::kClaim:
      c.status = TokenStatus::kClaim;
      return c;
    case HandshakeStatus::kGranted:
      c.status = TokenStatus::kGranted;
      return c;
    case HandshakeStatus::kInside:
      c.status = TokenStatus::kEntered;
      return c;
    case HandshakeStatus::kIdle:
      if (!t.parked) return std::nullopt;
      c.status = TokenStatus::kParked;
      c.direction = 0;
      c.claimStep = 0;
      return c;
    case HandshakeStatus::kDone:
      return std::nullopt;
  }
  return std::nullopt;
}

std::vector<CorridorToken> layerTokens(const CorridorHandshake& h) {
  std::vector<CorridorToken> tokens;
  h.forEachNewest([&](const HandshakeToken& t) {
    if (auto c = asCorridorToken(t)) tokens.push_back(*c);
  });
  return tokens;
}

Grant HandshakeLayer::evaluate(const CorridorToken& mine, std::int64_t step,
                               std::int64_t batchLimitSteps) const {
  const CorridorHandshake* h = handshakes_->of(mine.corridor);
  if (!h) return Grant::kGo;
  std::vector<CorridorToken> tokens = layerTokens(*h);
  // The opposite direction is the handshake's to keep out: left in, the step rule would also
  // let a claim join its stream ahead of earlier opposite claims, which the handshake does not.
  std::erase_if(tokens, [&](const CorridorToken& t) {
    return t.status != TokenStatus::kParked && t.direction != mine.direction;
  });
  return evaluateClaim(mine, tokens, step, batchLimitSteps);
}

std::optional<std::int8_t> HandshakeLayer::clearingEnd(const CorridorToken& parked) const {
  const CorridorHandshake* h = handshakes_->of(parked.corridor);
  if (!h) return std::nullopt;
  return corca::clearingEnd(parked, layerTokens(*h));
}

}  // namespace corca
