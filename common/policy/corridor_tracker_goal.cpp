// CorridorTracker, goals inside corridors (docs/corridor-tokens.md, "Goals inside corridors"):
// parked at a goal inside a corridor an agent publishes a parked token, clears out through the end
// of a claim that must pass its cell, and claims its way back in after that claim. These are the
// traversals it adds to its plan's; corridor_tracker.cpp runs them like any other.
#include <cstddef>
#include <limits>

#include "common/policy/corridor_tracker.h"

namespace corca {

void CorridorTracker::addManoeuvre(Kind kind, int direction, Cell entry,
                                   std::optional<Cell> entrySide, std::optional<Cell> exitSide,
                                   std::int32_t reach) {
  // The previous manoeuvre is done (next_ is at the end): reuse its slot.
  if (!legs_.empty() && legs_.back().kind != Kind::kPlan) legs_.pop_back();
  Traversal t;
  t.corridor = goalCorridor_;
  t.direction = direction;
  t.entersFromOutside = entrySide.has_value();
  t.leavesToOutside = exitSide.has_value();
  insertLeg(legs_.size(), Leg::added(kind, t, entry, entrySide, exitSide, reach));
}

std::optional<CorridorTracker::Outcome> CorridorTracker::holdGoalCorridor(
    const StaticWorld& world, std::int64_t step, const Vec2& position, Cell cell,
    const ClaimVerdicts* claims, const std::vector<const AgentState*>& neighbours) {
  if (goalCorridor_ < 0) return Outcome{};
  const Corridor& corridor = world.corridors.corridors()[static_cast<std::size_t>(goalCorridor_)];
  if (world.corridors.corridorAt(cell) != goalCorridor_) {
    if (!holding_) return Outcome{};
    // Out of it (cleared out, or pushed): back in through the nearer end, claimed like any entry.
    int end = -1;
    double bestSq = 0.0;
    for (int e = 0; e < 2; ++e) {
      if (!corridor.ends[e].outside) continue;
      const double d = absSq(world.grid.centre(*corridor.ends[e].outside) - position);
      if (end < 0 || d < bestSq) {
        end = e;
        bestSq = d;
      }
    }
    holding_ = false;
    if (end < 0) return Outcome{};
    addManoeuvre(Kind::kReentry, end, corridor.ends[end].inside, corridor.ends[end].outside,
                 std::nullopt, goalIndex_);
    // Claiming at once, it would be ahead of the claimant it cleared out for whenever that one
    // had stepped back to let it out (its claim is re-dated by its distance): both would go
    // round for ever (neighbouring goals in one aisle).
    phase_ = Phase::kDeferring;
    deferSince_ = step;
    return std::nullopt;
  }
  holding_ = true;
  const CorridorToken parked = parkedToken();
  std::optional<int> end;
  if (claims)
    if (const auto claimant = claims->clearingEnd(parked)) end = *claimant;
  if (!end) end = endBeyondMe(world, position, neighbours);
  if (!end || !corridor.ends[*end].outside) return Outcome{parked, false, {}, {}};
  // In the way of a claim: out through the claimant's end, moving towards it (the opposite
  // direction), with a claim dated -1 like any agent already inside; it waits until the
  // corridor is free of the claimant's direction, which keeps the corridor one-way.
  addManoeuvre(Kind::kClearing, 1 - *end, cell, std::nullopt, corridor.ends[*end].outside, -1);
  phase_ = Phase::kClaiming;
  claimStep_ = -1;
  return std::nullopt;
}

std::optional<int> CorridorTracker::endBeyondMe(
    const StaticWorld& world, const Vec2& position,
    const std::vector<const AgentState*>& neighbours) const {
  const CorridorMap& map = world.corridors;
  const std::int32_t mine = map.indexInCorridor(world.grid.cellAt(position));
  for (const AgentState* n : neighbours) {
    if (n->mode == AgentMode::kParked || n->mode == AgentMode::kDrift) continue;
    const Cell at = world.grid.cellAt(n->position);
    if (map.corridorAt(at) != goalCorridor_) continue;
    const std::int32_t theirs = map.indexInCorridor(at);
    const Vec2 toMe = position - n->position;
    if (theirs == mine || (n->waypoint - n->position).dot(toMe) <= absSq(toMe)) continue;
    return theirs < mine ? 1 : 0;
  }
  return std::nullopt;
}

bool CorridorTracker::anyoneInside(const StaticWorld& world,
                                   const std::vector<const AgentState*>& neighbours) const {
  for (const AgentState* n : neighbours)
    if (n->mode != AgentMode::kParked &&
        world.corridors.corridorAt(world.grid.cellAt(n->position)) == goalCorridor_)
      return true;
  return false;
}

}  // namespace corca
