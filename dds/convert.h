// The core's messages to and from their DDS topic types, field for field (bit-exact doubles).
#pragma once

#include <cstdint>
#include <optional>

#include "common/protocol/corridor_token.h"
#include "common/protocol/fallback_messages.h"
#include "common/protocol/messages.h"
#include "common/protocol/token_handshake.h"
#include "common/realtime/loop_stats.h"
#include "idl/corca_messages.h"

namespace corca::dds {

idl::AgentState toIdl(const AgentState& s, std::uint8_t fallbackPhase = 0);
AgentState fromIdl(const idl::AgentState& s);
idl::CorridorToken toIdl(const CorridorToken& t, std::int64_t sentStep);
CorridorToken fromIdl(const idl::CorridorToken& t);
idl::HandshakeToken toIdl(const HandshakeToken& t);
// nullopt for a status outside HandshakeStatus (a sender's bug or a hostile one): dropped.
std::optional<HandshakeToken> fromIdl(const idl::HandshakeToken& t);

// The fallback messages of one sender's outbox into a bundle, and back.
void addToBundle(const FallbackOutbox& outbox, idl::StateBundle& bundle);
FallbackOutbox fallbackOf(const idl::StateBundle& bundle);
idl::GroupKey toIdl(const FallbackGroupKey& k);
FallbackGroupKey fromIdl(const idl::GroupKey& k);

// A wall-clock loop's statistics into a bundle (histograms as their nonzero bins), and back:
// nullopt when the bundle carries none. Counts from a hostile sender cannot index past the
// histogram: a bin beyond it counts in the last.
void addLoopStats(const LoopStats& stats, idl::StateBundle& bundle);
std::optional<LoopStats> loopStatsOf(const idl::StateBundle& bundle);

}  // namespace corca::dds
