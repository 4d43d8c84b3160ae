// The drift and the yield as units over a Neighbourhood view, without an Agent around them.
#include <gtest/gtest.h>

#include <vector>

#include "common/policy/agent_drift.h"
#include "common/policy/agent_yield.h"
#include "tests/unit/test_grids.h"

namespace corca {
namespace {

// An open 7x7 room; the agent stands at the centre of cell (3, 3).
struct OpenRoom {
  OpenRoom()
      : world(test::gridFromRows(std::vector<std::string>(7, std::string(7, '.'))),
              test::corcaParams()),
        here(world.grid.centre({3, 3})) {
    seen.reserve(4);  // add() hands out references into it
  }

  // The view of the agent at `here` with its neighbours (nearest first) and its way.
  Neighbourhood around(Vec2 waypoint, bool onFinalLeg) {
    ranked.clear();
    for (const AgentState& s : seen)
      ranked.push_back(RankedNeighbour{absSq(s.position - here), &s});
    return Neighbourhood{world, 0, here, ranked, waypoint, waypoint, onFinalLeg, -1, std::nullopt};
  }

  AgentState& add(Vec2 position, Vec2 preferredVelocity, AgentMode mode) {
    AgentState& s = seen.emplace_back();
    s.id = static_cast<std::int32_t>(seen.size());
    s.position = position;
    s.preferredVelocity = preferredVelocity;
    s.waypoint = position + preferredVelocity;
    s.mode = mode;
    return s;
  }

  StaticWorld world;
  Vec2 here;
  std::vector<AgentState> seen;
  std::vector<RankedNeighbour> ranked;
};

TEST(AgentDrift, StepsAsideFromAPusherAtItsSpeed) {
  OpenRoom room;
  room.add(room.here - Vec2(0.7, 0.0), Vec2(0.8, 0.0), AgentMode::kOrca);
  const Vec2 v = driftVelocity(room.around(room.here, false), room.here);
  EXPECT_NEAR(v.norm(), 0.8, 1e-12);
  EXPECT_NEAR(v.x(), 0.0, 1e-12);
}

TEST(AgentDrift, WithNobodyNearbyItEasesBackToWhereTheWaitBegan) {
  OpenRoom room;
  const Vec2 origin = room.here - Vec2(0.0, 1.0);
  const Vec2 v = driftVelocity(room.around(room.here, false), origin);
  // driftAlpha of full speed, straight back.
  EXPECT_TRUE(v.isApprox(Vec2(0.0, -room.world.params.driftAlpha)));
}

TEST(AgentDrift, AnAgentOnTheMoveNearbyHoldsItWhereItIs) {
  OpenRoom room;
  // Within the hold reach, heading away: it pushes nobody, but the agent does not drift back.
  room.add(room.here + Vec2(1.5, 0.0), Vec2(1.0, 0.0), AgentMode::kOrca);
  const Vec2 v = driftVelocity(room.around(room.here, false), room.here - Vec2(0.0, 1.0));
  EXPECT_TRUE(v.isZero(0.0));
}

TEST(AgentDrift, OtherDriftersNeitherPushNorHold) {
  OpenRoom room;
  room.add(room.here - Vec2(0.7, 0.0), Vec2(0.8, 0.0), AgentMode::kDrift);
  const Vec2 v = driftVelocity(room.around(room.here, false), room.here - Vec2(0.0, 1.0));
  EXPECT_TRUE(v.isApprox(Vec2(0.0, -room.world.params.driftAlpha)));
}

TEST(AgentYield, ParkedOnANeighboursWaypointItHeadsForTheNeighbour) {
  OpenRoom room;
  AgentState& other = room.add(room.world.grid.centre({5, 3}), Vec2::Zero(), AgentMode::kOrca);
  other.waypoint = room.here;
  const GoalMouth mouth = findGoalMouth(room.world, room.here);
  const YieldDecision y = yieldAtGoal(room.around(room.here, true), mouth, true);
  ASSERT_TRUE(y.target.has_value());
  EXPECT_TRUE(y.target->isApprox(other.position));
  // Not on its final leg, it has no goal to yield at.
  EXPECT_FALSE(yieldAtGoal(room.around(room.here, false), mouth, true).target.has_value());
}

TEST(AgentYield, TheFartherOfTwoPressedAtASharedWaypointBacksAwayAtHalfSpeed) {
  OpenRoom room;
  const Vec2 waypoint = room.world.grid.centre({5, 3});
  AgentState& nearer = room.add(room.here + Vec2(0.8, 0.0), Vec2(1.0, 0.0), AgentMode::kOrca);
  nearer.waypoint = waypoint;
  const GoalMouth mouth = findGoalMouth(room.world, waypoint);
  const YieldDecision y = yieldAtGoal(room.around(waypoint, false), mouth, false);
  EXPECT_FALSE(y.target.has_value());
  ASSERT_TRUE(y.velocity.has_value());
  EXPECT_TRUE(y.velocity->isApprox(Vec2(-0.5 * room.world.params.maxSpeed, 0.0)));
  // Parked, it does not back away.
  EXPECT_FALSE(yieldAtGoal(room.around(waypoint, false), mouth, true).velocity.has_value());
}

}  // namespace
}  // namespace corca
