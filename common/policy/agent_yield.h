// Yielding at the goal (paper, Algorithm 3, lines 9-11): when an agent at or near its goal gives
// way to a neighbour, and where it goes, with the exceptions corridors and their mouths call for.
#pragma once

#include <optional>

#include "common/policy/neighbourhood.h"

namespace corca {

// The yield's own state: whether the goal lies next to a corridor, outside it, and if so the unit
// step from the goal's cell into the corridor. It depends on the map only, and is found once.
struct GoalMouth {
  bool known = false;
  std::optional<Vec2> into;
};
GoalMouth findGoalMouth(const StaticWorld& world, const Vec2& goal);

struct YieldDecision {
  std::optional<Vec2> target;    // head here instead of the waypoint, without stopping there
  std::optional<Vec2> velocity;  // or back away from a neighbour at this preferred velocity
};

// `parked`: the agent is within the goal tolerance of its goal.
YieldDecision yieldAtGoal(const Neighbourhood& around, const GoalMouth& mouth, bool parked);

}  // namespace corca
