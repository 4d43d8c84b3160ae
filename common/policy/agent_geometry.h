// Geometry the agent's yielding and drifting share (agent_yield.cpp, agent_drift.cpp): how wide a
// body is, which side of a neighbour's line an agent is on, and whether there is room to step
// there.
#pragma once

#include "common/config/params.h"
#include "common/planning/line_of_sight.h"
#include "common/protocol/messages.h"
#include "common/world/static_world.h"

namespace corca::agent_geometry {

// A body's width: the distance between two agents' centres when their discs, safety margin
// included, touch. Stepping aside by it takes an agent off a neighbour's line.
inline double bodyWidth(const Params& params) {
  return 2.0 * params.velocityRadius();
}

// The unit vector across a neighbour's heading (its preferred velocity, not zero) pointing to the
// side of its line that `position` is on: the way off that line.
inline Vec2 sideOfLine(const AgentState& s, const Vec2& position) {
  const Vec2 unit = s.preferredVelocity / s.preferredVelocity.norm();
  const Vec2 side(-unit.y(), unit.x());
  return side.dot(position - s.position) < 0.0 ? Vec2(-side) : side;
}

// Room for a body's width from `from` along `dir` (a unit vector), by the true radius.
inline bool roomAlong(const StaticWorld& world, const Vec2& from, const Vec2& dir) {
  const double body = bodyWidth(world.params);
  return lineOfSight(world.grid, from, from + body * dir, world.params.radius);
}

}  // namespace corca::agent_geometry
