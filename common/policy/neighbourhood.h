// What the agent's yield and drift read of the step, as one read-only view: its own place, the
// neighbours it selected, the static world, and where its plan leads it. Built by Agent::decide()
// after the waypoint follower and the corridor tracker have had their say for the step.
#pragma once

#include <cstdint>
#include <optional>
#include <span>

#include "common/policy/corridor_tracker.h"
#include "common/protocol/messages.h"
#include "common/world/static_world.h"

namespace corca {

// A neighbour the agent selected, with its squared distance from the agent.
struct RankedNeighbour {
  double distSq = 0.0;
  const AgentState* state = nullptr;
};

struct Neighbourhood {
  const StaticWorld& world;
  std::int32_t id = -1;  // the agent's own
  Vec2 position = Vec2::Zero();
  // Within the observation range, at most maxNeighbours of them, nearest first (equal distances:
  // lower id first), the agent itself excluded.
  std::span<const RankedNeighbour> neighbours;
  Vec2 goal = Vec2::Zero();
  Vec2 waypoint = Vec2::Zero();                        // the one it heads for now
  bool onFinalLeg = false;                             // that waypoint is the goal
  int awaitedCorridor = -1;                            // the corridor it deals with next (-1: none)
  std::optional<CorridorTracker::Passage> lastPassed;  // the corridor it passed last, if any
};

}  // namespace corca
