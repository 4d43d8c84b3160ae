// Messages agents exchange (paper, Algorithm 1 lines 4-5: agents observe their neighbours).
// The in-process engine's local bus and the DDS runtime carry exactly these: a message sent at
// step k is seen at step k+1, and a decision reads nothing else about other agents.
#pragma once

#include <cstdint>

#include "common/geometry/vec2.h"

namespace corca {

enum class AgentMode : std::uint8_t {
  kOrca = 0,    // following waypoints with ORCA
  kDrift = 1,   // waiting at a corridor, drifting with neighbours (C-ORCA*)
  kMapf = 2,    // executing a fallback MAPF plan (-MAPF variants)
  kParked = 3,  // at its goal
};

// What a neighbour needs to know about an agent, published after it moved.
struct AgentState {
  std::int32_t id = 0;
  std::int64_t step = 0;  // the step after which this state holds
  Vec2 position = Vec2::Zero();
  Vec2 velocity = Vec2::Zero();
  Vec2 preferredVelocity = Vec2::Zero();
  Vec2 waypoint = Vec2::Zero();  // current waypoint (the goal once parked)
  AgentMode mode = AgentMode::kOrca;
  // While waiting at a corridor (drift mode): which one and from which side. Neighbours that come
  // close treat this agent's position as part of the corridor (the paper's temporary expansion).
  std::int32_t waitingCorridor = -1;
  std::int8_t waitingDirection = 0;
  // -MAPF variants only (docs/fallback-protocol.md): mean speed below the trigger threshold over
  // the trigger window, and the initiator of the fallback group the agent is in (-1: none).
  bool stalled = false;
  // Waiting for a corridor or slow next to an agent that is queueing (C-ORCA*-MAPF): a crowd
  // held back by the token protocol, where no fallback starts.
  bool queueing = false;
  std::int32_t fallbackGroup = -1;
  // Not on the wire: how much further than its position the receiver must assume the agent
  // may be (m), for a state that has aged on its way (the wall-clock loop, common/realtime).
  // Zero in lock-step, where every state is of the step just before.
  double uncertainty = 0.0;
};

}  // namespace corca
