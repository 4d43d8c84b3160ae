// The core's messages to and from their DDS topic types, field for field (bit-exact doubles).
#pragma once

#include <cstdint>

#include "common/protocol/corridor_token.h"
#include "common/protocol/messages.h"
#include "idl/corca_messages.h"

namespace corca::dds {

idl::AgentState toIdl(const AgentState& s);
AgentState fromIdl(const idl::AgentState& s);
idl::CorridorToken toIdl(const CorridorToken& t, std::int64_t sentStep);
CorridorToken fromIdl(const idl::CorridorToken& t);

}  // namespace corca::dds
