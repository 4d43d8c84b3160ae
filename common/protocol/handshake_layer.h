// The step rule's same-direction order on top of the corridor handshake (docs/corridor-tokens.md,
// "How the tracker drives the handshake"). The handshake (token_handshake.h) keeps the two
// directions apart under any delay; which agent of one direction goes first, parked agents in the
// way and agents that stop short are not a safety matter, and are decided here by the rule of
// corridor_token.h applied to the newest handshake tokens of the group, read as corridor tokens.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "common/protocol/agent_handshakes.h"
#include "common/protocol/claim_digest.h"
#include "common/protocol/corridor_token.h"
#include "common/protocol/token_handshake.h"

namespace corca {

// `t` read as a corridor token: claim, granted, inside as kClaim, kGranted, kEntered; parked as
// kParked at its cell; nullopt for idle and done tokens, which hold and ask nothing.
std::optional<CorridorToken> asCorridorToken(const HandshakeToken& t);

// The newest tokens of `h`'s live members, as corridor tokens (asCorridorToken).
std::vector<CorridorToken> layerTokens(const CorridorHandshake& h);

// Verdicts for the corridor tracker under the handshake, from one agent's handshakes: evaluate()
// is the step rule without the opposite direction (that is the handshake's), so kGo means "may
// ask the handshake for the grant now"; clearingEnd() is corridor_token.h's on the newest tokens.
class HandshakeLayer final : public ClaimVerdicts {
 public:
  explicit HandshakeLayer(const AgentHandshakes& handshakes) : handshakes_(&handshakes) {}

  Grant evaluate(const CorridorToken& mine, std::int64_t step,
                 std::int64_t batchLimitSteps) const override;
  std::optional<std::int8_t> clearingEnd(const CorridorToken& parked) const override;

 private:
  const AgentHandshakes* handshakes_;
};

}  // namespace corca
