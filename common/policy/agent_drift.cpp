#include "common/policy/agent_drift.h"

#include "common/policy/agent_geometry.h"
#include "common/policy/steering.h"

namespace corca {
namespace {

using agent_geometry::bodyWidth;
using agent_geometry::roomAlong;
using agent_geometry::sideOfLine;

// How far beyond a pusher's reach an agent on the move keeps a drifting one from drifting back, m:
// drifting back as soon as it is out of the push, a claimant would creep back up on the agent
// about to pass it.
constexpr double kDriftHoldMargin = 0.5;

// A neighbour on the move whose way leads through `corridor` (it stands in it, or its waypoint
// lies in the corridor or next to one of its ends), with `position` ahead on its line within a
// body's width. The one passing through the corridor an agent waits for must get out at the far
// mouth, where the agents waiting in the other direction stand; when they only give way once it
// is within a body of them, its ORCA sees them as a wall across the exit from the other end and
// it is pressed back into its own queue.
bool headsThrough(const StaticWorld& world, const AgentState& s, int corridor,
                  const Vec2& position) {
  if (corridor < 0 || s.mode == AgentMode::kParked) return false;
  const Grid& grid = world.grid;
  const CorridorMap& map = world.corridors;
  const auto nearCorridor = [&](const Vec2& p) {
    const Cell c = grid.cellAt(p);
    if (map.corridorAt(c) == corridor) return true;
    for (const CorridorEnd& end : map.corridors()[static_cast<std::size_t>(corridor)].ends)
      if (end.outside && *end.outside == c) return true;
    return false;
  };
  if (!nearCorridor(s.waypoint) && !nearCorridor(s.position)) return false;
  const double speedSq = absSq(s.preferredVelocity);
  if (speedSq <= 0.0) return false;
  const Vec2 ahead = position - s.position;
  const double along = ahead.dot(s.preferredVelocity);
  const double lateralSq = absSq(ahead) - along * along / speedSq;
  const double body = bodyWidth(world.params);
  return lateralSq < body * body;
}

}  // namespace

// The neighbour that counts is the one of largest preferred velocity among those close by,
// heading into this agent and not drifting themselves (their published preferred velocity is
// prefVORCA towards their waypoint, as in the paper). Other drifters do not count: copying them
// lets a waiting crowd reinforce its own motion and wander off as a flock. With nobody close by
// pushing, one further off that heads through the awaited corridor with this agent on its line
// counts (headsThrough).
Vec2 driftVelocity(const Neighbourhood& around, const Vec2& origin) {
  const StaticWorld& world = around.world;
  const Vec2& position = around.position;
  const AgentState* strongest = nullptr;
  // Only agents close by and heading into this one push it; being carried off by passers-by
  // would take a waiting agent far from the corridor it waits for.
  const double pushReach = bodyWidth(world.params) + world.params.expansionReach;
  const double holdReach = pushReach + kDriftHoldMargin;
  bool activeNearby = false;
  const AgentState* through = nullptr;
  const int awaited = around.awaitedCorridor;
  for (const auto& [d, s] : around.neighbours) {
    if (s->mode == AgentMode::kDrift) continue;
    if (d <= holdReach * holdReach) activeNearby = true;
    if (s->preferredVelocity.dot(position - s->position) <= 0.0) continue;
    if (d <= pushReach * pushReach) {
      if (!strongest || absSq(s->preferredVelocity) > absSq(strongest->preferredVelocity))
        strongest = s;
    } else if (!through && headsThrough(world, *s, awaited, position)) {
      through = s;
    }
  }
  if (!strongest) strongest = through;
  if (strongest) {
    // Step aside from the pusher's line at the pusher's speed. Copying its velocity, as the paper
    // does, carries waiting agents ahead of it; at a corridor mouth that walks them into the
    // barrier and jams the agent that was granted the corridor. The exception is a one-cell
    // aisle (no room on either side), where standing still blocks the only way through: there
    // the agent backs away ahead of the pusher. Not beside a single wall: a pusher going the same
    // way along it would drive the agent far from its corridor.
    const Vec2 along = strongest->preferredVelocity;
    const double speed = along.norm();
    const Vec2 side = sideOfLine(*strongest, position);
    const double body = bodyWidth(world.params);
    // Room is first judged where the agent stands, then from its cell's centre: an agent pressed
    // against the wall beside a corridor mouth has no room where it stands, but its cell has; it
    // steps aside towards that spot instead of backing into the mouth it must not enter.
    // Never into the awaited corridor: its mouth is a wall while the agent waits.
    const auto aside = [&](const Vec2& from, const Vec2& dir) {
      return roomAlong(world, from, dir) &&
             (awaited < 0 ||
              world.corridors.corridorAt(world.grid.cellAt(from + body * dir)) != awaited);
    };
    if (aside(position, side)) return speed * side;
    if (aside(position, -side)) return -speed * side;
    const Vec2 centre = world.grid.centre(world.grid.cellAt(position));
    for (const Vec2& dir : {side, Vec2(-side)}) {
      if (aside(centre, dir)) {
        const Vec2 to = centre + body * dir - position;
        return to * (speed / to.norm());
      }
    }
    return along;
  }
  // Back to the drift origin only with nobody on the move nearby (the paper: with no neighbour).
  // Drifting back among agents on the move, claimants waiting at a crossing creep up on the
  // granted agent, whose ORCA then freezes it short of the crossing's centre.
  if (activeNearby) return Vec2::Zero();
  return world.params.driftAlpha * towards(world.params, position, origin, true);
}

}  // namespace corca
