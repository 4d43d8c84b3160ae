// Geometry the agent's yielding and drifting share (agent.cpp, agent_yield.cpp): which side of a
// neighbour's line an agent is on, and whether there is room to step there.
#pragma once

#include "common/planning/line_of_sight.h"
#include "common/protocol/messages.h"
#include "common/world/static_world.h"

namespace corca::agent_geometry {

// The unit vector across a neighbour's heading (its preferred velocity, not zero) pointing to the
// side of its line that `position` is on: the way off that line.
inline Vec2 sideOfLine(const AgentState& s, const Vec2& position) {
  const Vec2 unit = s.preferredVelocity / s.preferredVelocity.norm();
  const Vec2 side(-unit.y(), unit.x());
  return side.dot(position - s.position) < 0.0 ? Vec2(-side) : side;
}

// Room for a body's width from `from` along `dir` (a unit vector), by the true radius.
inline bool roomAlong(const StaticWorld& world, const Vec2& from, const Vec2& dir) {
  const double body = 2.0 * world.params.velocityRadius();
  return lineOfSight(world.grid, from, from + body * dir, world.params.radius);
}

}  // namespace corca::agent_geometry
