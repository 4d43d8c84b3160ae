// Whole-run scenarios of the C-ORCA* behaviours on tiny maps.
#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>

#include "common/engine/local_bus.h"
#include "common/engine/simulation.h"
#include "tests/unit/test_grids.h"

namespace corca {
namespace {

StopReason runToEnd(const Grid& grid, Algorithm algo, const std::vector<AgentTask>& tasks) {
  Params params;
  params.algorithm = algo;
  params.maxSteps = 4000;
  auto world = std::make_shared<const StaticWorld>(grid, params);
  Simulation sim(world, tasks, preprocess(*world, tasks));
  while (!sim.finished()) sim.step();
  EXPECT_EQ(sim.monitor().agentCollisions(), 0);
  EXPECT_EQ(sim.monitor().obstacleCollisions(), 0);
  return sim.monitor().stopReason();
}

std::shared_ptr<const StaticWorld> corcaWorld(const Grid& grid) {
  return std::make_shared<const StaticWorld>(grid, test::corcaParams());
}

// A neighbour on the move at `position`, heading for `waypoint` along `heading`.
AgentState movingNeighbour(Vec2 position, Vec2 waypoint, Vec2 heading) {
  AgentState s;
  s.id = 1;
  s.position = std::move(position);
  s.waypoint = std::move(waypoint);
  s.preferredVelocity = std::move(heading);
  s.mode = AgentMode::kOrca;
  return s;
}

// Delivers, next step, `holder`'s token for `opening` from the direction opposite the claimant's,
// together with the claim the claimant published in `claim`.
void deliverOpposite(LocalBus& bus, const Traversal& opening, CorridorToken holder,
                     const Decision& claim) {
  holder.corridor = opening.corridor;
  holder.direction = static_cast<std::int8_t>(1 - opening.direction);
  bus.publish(holder);
  bus.publish(*claim.token);
  bus.advance();
}

// A C-ORCA* agent parked at its goal, cell (3, 3) of an open grid, for the yield tests.
struct ParkedInTheOpen {
  explicit ParkedInTheOpen(int rows)
      : world(test::gridFromRows(std::vector<std::string>(rows, std::string(7, '.'))),
              test::corcaParams()),
        goal(world.grid.centre({3, 3})),
        agent(0, goal, AgentPlan{{goal}, {}, {}}, behaviourOf(Algorithm::kCorca)) {}
  Decision decide(std::int64_t step, const AgentState& other) {
    Inbox inbox;
    inbox.states = {&other};
    return agent.decide(world, step, SelfState{goal, Vec2::Zero()}, inbox);
  }

  StaticWorld world;
  Vec2 goal;
  Agent agent;
};

TEST(CorcaScenario, OppositeAgentsInALongCorridorBothArriveUnderCorcaButDeadlockUnderOrca) {
  const Grid grid = test::twoRooms();
  // Each starts at its corridor mouth with its goal in the far room.
  const std::vector<AgentTask> tasks = {{grid.centre({5, 3}), grid.centre({15, 3}), 2},
                                        {grid.centre({13, 3}), grid.centre({3, 3}), 3}};
  EXPECT_EQ(runToEnd(grid, Algorithm::kCorca, tasks), StopReason::kSolved);
  EXPECT_NE(runToEnd(grid, Algorithm::kOrca, tasks), StopReason::kSolved);
}

TEST(CorcaScenario, CorridorIsFoundAndBothAgentsTraverseIt) {
  const Grid grid = test::twoRooms();
  auto world = corcaWorld(grid);
  ASSERT_EQ(world->corridors.corridors().size(), 1u);
  const std::vector<AgentTask> tasks = {{grid.centre({5, 3}), grid.centre({15, 3}), 2},
                                        {grid.centre({13, 3}), grid.centre({3, 3}), 3}};
  const FleetPlan plan = preprocess(*world, tasks);
  ASSERT_EQ(plan.agents[0].traversals.size(), 1u);
  ASSERT_EQ(plan.agents[1].traversals.size(), 1u);
  EXPECT_NE(plan.agents[0].traversals[0].direction, plan.agents[1].traversals[0].direction);
}

// An agent can be swept past a corridor it was claiming without being seen inside it (here it
// jumps there, beyond the progress look-ahead). Parked at its goal, it must not go on claiming:
// its claim, once granted, would make every later agent of its direction wait for good.
TEST(CorcaScenario, AgentParkedAtItsGoalDropsAClaimItNoLongerNeeds) {
  const Grid grid = test::gridFromRows({
      "@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@",
      "@...@......................................@",
      "@..........................................@",
      "@...@......................................@",
      "@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@",
  });
  auto world = corcaWorld(grid);
  const std::vector<AgentTask> tasks = {{grid.centre({3, 2}), grid.centre({41, 2}), 2}};
  const FleetPlan plan = preprocess(*world, tasks);
  ASSERT_EQ(plan.agents[0].traversals.size(), 1u);
  Agent agent(0, tasks[0].goal, plan.agents[0], behaviourOf(Algorithm::kCorca));
  Inbox inbox;
  const Decision claim = agent.decide(*world, 0, SelfState{tasks[0].start, Vec2::Zero()}, inbox);
  ASSERT_TRUE(claim.token.has_value());
  const Decision parked = agent.decide(*world, 1, SelfState{tasks[0].goal, Vec2::Zero()}, inbox);
  EXPECT_FALSE(parked.token.has_value());
  EXPECT_EQ(parked.mode, AgentMode::kParked);
}

// Algorithm 3, lines 9-11: parked on a neighbour's waypoint, an agent heads for the neighbour.
TEST(CorcaScenario, AgentParkedOnANeighboursWaypointYields) {
  ParkedInTheOpen parked(7);
  AgentState other;
  other.id = 1;
  other.position = parked.world.grid.centre({5, 3});
  other.waypoint = parked.goal;
  other.mode = AgentMode::kOrca;
  const Decision d = parked.decide(0, other);
  EXPECT_TRUE(d.waypoint.isApprox(other.position));
  EXPECT_GT(d.preferredVelocity.norm(), 0.5);

  other.waypoint = parked.world.grid.centre({5, 5});  // no longer needs this goal: stay
  const Decision stay = parked.decide(1, other);
  EXPECT_TRUE(stay.waypoint.isApprox(parked.goal));
  EXPECT_LT(stay.preferredVelocity.norm(), 1e-9);
}

// Parked at a door's mouth, an agent does not yield by changing places with the neighbours whose
// way leads through its goal: that took it into the door without a token, in the way of whoever
// is granted it. It steps aside off the neighbour's line, outside the door.
TEST(CorcaScenario, AgentParkedAtAMouthYieldsAsideNotIntoTheCorridor) {
  const StaticWorld world(test::twoRoomsWithADoor(), test::corcaParams());
  const Vec2 goal = world.grid.centre({5, 3});
  const auto yieldTo = [&](Vec2 from, Vec2 heading) {
    Agent parked(0, goal, AgentPlan{{goal}, {}, {}}, behaviourOf(Algorithm::kCorca));
    const AgentState coming = movingNeighbour(from, goal, heading);
    Inbox inbox;
    inbox.states = {&coming};
    return parked.decide(world, 0, SelfState{goal, Vec2::Zero()}, inbox).waypoint;
  };
  for (const Vec2& to : {yieldTo(world.grid.centre({4, 3}), Vec2(1.0, 0.0)),      // out of it
                         yieldTo(world.grid.centre({6, 3}), Vec2(-1.0, 0.0))}) {  // heading in
    EXPECT_EQ(world.corridors.corridorAt(world.grid.cellAt(to)), -1);
    EXPECT_NEAR(to.x(), goal.x(), 1e-9);
    EXPECT_GT(std::abs(to.y() - goal.y()), 0.5);
  }
  // Away from any corridor it changes places, as the paper has it.
  const Vec2 open = world.grid.centre({6, 1});
  Agent parked(0, open, AgentPlan{{open}, {}, {}}, behaviourOf(Algorithm::kCorca));
  const AgentState coming = movingNeighbour(world.grid.centre({7, 1}), open, Vec2(-1.0, 0.0));
  Inbox inbox;
  inbox.states = {&coming};
  const Decision d = parked.decide(world, 0, SelfState{open, Vec2::Zero()}, inbox);
  EXPECT_TRUE(d.waypoint.isApprox(coming.position));
}

// In twoRoomsWithADoor, a plan along the middle row from (2, 3) to (lastX, 3), through the door.
AgentPlan alongTheMiddleRow(const StaticWorld& world, int lastX) {
  AgentPlan plan{{world.grid.centre({2, 3}), world.grid.centre({lastX, 3})}, {}, {}};
  for (int x = 2; x <= lastX; ++x) plan.guidance.push_back(Cell{x, 3});
  plan.traversals = corridorTraversals(world.corridors, plan.guidance);
  return plan;
}

// One decision per cell of the middle row in `xs`, hearing nobody (every claim is granted);
// returns the next step.
std::int64_t walkTheMiddleRow(Agent& agent, const StaticWorld& world,
                              std::initializer_list<int> xs) {
  const Inbox none;
  std::int64_t step = 0;
  for (const int x : xs)
    agent.decide(world, step++, SelfState{world.grid.centre({x, 3}), Vec2::Zero()}, none);
  return step;
}

// Its goal at a corridor's mouth, an agent pushed a little off it still stands in the way in: it
// keeps yielding within a cell of the goal instead of pressing back onto it against the agent
// coming through. Pushed back into the corridor it came by, it goes out the way it came ahead of
// an agent coming in through its goal's mouth, and with nobody coming it heads back onto its goal.
TEST(CorcaScenario, AgentNudgedOffAGoalAtAMouthStillYieldsAndGoesOutAheadOfAnEntrant) {
  const StaticWorld world(test::twoRoomsWithADoor(), test::corcaParams());
  const Vec2 goal = world.grid.centre({5, 3});
  // Come from the left room through the door, which it claimed, entered and left for its goal.
  const AgentPlan plan = alongTheMiddleRow(world, 5);
  const auto decideAt = [&](Vec2 position, const AgentState& coming) {
    Agent agent(0, goal, plan, behaviourOf(Algorithm::kCorca));
    const std::int64_t step = walkTheMiddleRow(agent, world, {3, 3, 4, 5});
    Inbox inbox;
    inbox.states = {&coming};
    return agent.decide(world, step, SelfState{position, Vec2::Zero()}, inbox).waypoint;
  };
  const AgentState entrant = movingNeighbour(world.grid.centre({6, 3}), goal, Vec2(-1.0, 0.0));
  const Vec2 nudged = decideAt(goal + Vec2(0.0, 0.3), entrant);
  EXPECT_GT(std::abs(nudged.y() - goal.y()), 0.5);  // aside, off the line in
  EXPECT_EQ(world.corridors.corridorAt(world.grid.cellAt(nudged)), -1);
  const Vec2 inTheDoor = world.grid.centre({4, 3}) + Vec2(0.3, 0.0);
  EXPECT_TRUE(decideAt(inTheDoor, entrant).isApprox(world.grid.centre({3, 3})));
  // Someone leaving the far room the other way is not coming in through the goal's mouth.
  const AgentState leaving = movingNeighbour(world.grid.centre({2, 3}), goal, Vec2(1.0, 0.0));
  EXPECT_TRUE(decideAt(inTheDoor, leaving).isApprox(goal));
}

// An agent that has passed every corridor of its plan still claims the last one again once pushed
// back to the side it entered it from: the tracker is consulted there, not only while a corridor
// of the plan lies ahead.
TEST(CorcaScenario, AgentPushedBackThroughTheDoorItPassedClaimsItAgain) {
  const StaticWorld world(test::twoRoomsWithADoor(), test::corcaParams());
  const Vec2 goal = world.grid.centre({6, 3});
  const AgentPlan plan = alongTheMiddleRow(world, 6);
  Agent agent(0, goal, plan, behaviourOf(Algorithm::kCorca));
  std::int64_t step = walkTheMiddleRow(agent, world, {3, 3, 4, 5, 6});
  const Inbox none;
  EXPECT_FALSE(
      agent.decide(world, step++, SelfState{world.grid.centre({6, 2}), Vec2::Zero()}, none).token);
  const Decision back =
      agent.decide(world, step, SelfState{world.grid.centre({3, 3}), Vec2::Zero()}, none);
  ASSERT_TRUE(back.token);
  EXPECT_EQ(back.token->corridor, world.corridors.corridorAt({4, 3}));
  EXPECT_EQ(back.token->direction, plan.traversals.front().direction);
  EXPECT_EQ(back.token->status, TokenStatus::kClaim);
}

// Whoever comes through the mouth passes the goal's cell along the corridor's axis: an agent
// parked there steps off that axis, on the side away from a neighbour coming at an angle, not off
// the neighbour's own line, which led across its way.
TEST(CorcaScenario, AgentParkedAtAMouthStepsOffTheCorridorsAxisAwayFromTheEntrant) {
  const StaticWorld world(test::twoRoomsWithADoor(), test::corcaParams());
  const Vec2 goal = world.grid.centre({5, 3});
  Agent parked(0, goal, AgentPlan{{goal}, {}, {}}, behaviourOf(Algorithm::kCorca));
  const Vec2 from = world.grid.centre({6, 4});
  const AgentState coming = movingNeighbour(from, goal, (goal - from).normalized());
  Inbox inbox;
  inbox.states = {&coming};
  const Vec2 to = parked.decide(world, 0, SelfState{goal, Vec2::Zero()}, inbox).waypoint;
  EXPECT_NEAR(to.x(), goal.x(), 1e-9);
  EXPECT_LT(to.y(), goal.y() - 0.5);
}

// Agents waiting for the door have its mouth, the goal here, as their waypoint, but they are not
// coming: the agent parked there stays.
TEST(CorcaScenario, AgentParkedAtAMouthDoesNotYieldToTheAgentsWaitingThere) {
  const StaticWorld world(test::twoRoomsWithADoor(), test::corcaParams());
  const Vec2 goal = world.grid.centre({5, 3});
  Agent parked(0, goal, AgentPlan{{goal}, {}, {}}, behaviourOf(Algorithm::kCorca));
  AgentState waiting = movingNeighbour(world.grid.centre({6, 2}), goal, Vec2::Zero());
  waiting.mode = AgentMode::kDrift;
  waiting.waitingCorridor = world.corridors.corridorAt({4, 3});
  Inbox inbox;
  inbox.states = {&waiting};
  const Decision d = parked.decide(world, 0, SelfState{goal, Vec2::Zero()}, inbox);
  EXPECT_TRUE(d.waypoint.isApprox(goal));
}

// ORCA keeps an agent heading straight at a parked one creeping towards it, never pressed
// against it: held up that close, it still makes the parked agent give way.
TEST(CorcaScenario, AgentParkedInFrontOfAHeldUpNeighbourYields) {
  ParkedInTheOpen parked(9);
  AgentState other;
  other.id = 1;
  other.position = parked.goal - Vec2(0.1, 0.9);
  other.waypoint = parked.world.grid.centre({3, 8});
  other.preferredVelocity = Vec2(0.0, 1.0);
  other.velocity = Vec2(0.05, 0.0);
  other.mode = AgentMode::kOrca;
  const Decision d = parked.decide(0, other);
  EXPECT_TRUE(d.waypoint.isApprox(other.position));

  other.velocity = Vec2(0.0, 0.5);  // still moving: it may yet get round
  const Decision stay = parked.decide(1, other);
  EXPECT_TRUE(stay.waypoint.isApprox(parked.goal));
}

// Its goal in a room's corner, taken by a neighbour on its way out that this agent stands in the
// way of: the agent steps off the neighbour's line instead of pressing it into the corner, where
// neither could move again. Not for a neighbour waiting there, which the agent's push moves.
TEST(CorcaScenario, AgentNearItsGoalStepsAsideForTheNeighbourLeavingIt) {
  const Grid grid = test::gridFromRows({"@@@@@@@", "@.....@", "@.....@", "@.....@", "@@@@@@@"});
  const auto world = corcaWorld(grid);
  const Vec2 goal = grid.centre({1, 1});
  const Vec2 position = goal + Vec2(0.47, 0.47);
  Agent agent(0, goal, AgentPlan{{goal}, {}, {}}, behaviourOf(Algorithm::kCorca));
  AgentState taker = movingNeighbour(goal - Vec2(0.1, 0.1), grid.centre({1, 3}), Vec2(0.05, 1.0));
  Inbox inbox;
  inbox.states = {&taker};
  const Decision d = agent.decide(*world, 0, SelfState{position, Vec2::Zero()}, inbox);
  EXPECT_GT(d.waypoint.x(), position.x() + 0.5);  // across the taker's line, away from it
  EXPECT_NEAR(d.waypoint.y(), position.y(), 0.1);
  EXPECT_GT(d.preferredVelocity.x(), 0.5);

  taker.mode = AgentMode::kDrift;
  const Decision stay = agent.decide(*world, 1, SelfState{position, Vec2::Zero()}, inbox);
  EXPECT_TRUE(stay.waypoint.isApprox(goal));

  taker.mode = AgentMode::kOrca;
  taker.position = goal + Vec2(0.0, 1.2);  // off the goal: nothing to make way for
  const Decision on = agent.decide(*world, 2, SelfState{position, Vec2::Zero()}, inbox);
  EXPECT_TRUE(on.waypoint.isApprox(goal));
}

// Two agents pressed together on their way to the same waypoint: the one farther from it backs
// away and lets the other reach it; ORCA's reciprocal avoidance alone held both off it for good.
TEST(CorcaScenario, FartherOfTwoAgentsSharingAWaypointBacksAway) {
  const Grid grid = test::gridFromRows(std::vector<std::string>(7, std::string(7, '.')));
  const auto world = corcaWorld(grid);
  const Vec2 shared = grid.centre({3, 3});
  const Vec2 goal = grid.centre({3, 6});
  const Vec2 position = shared + Vec2(0.6, 0.0);
  Agent agent(0, goal, AgentPlan{{grid.centre({6, 3}), shared, goal}, {}, {}},
              behaviourOf(Algorithm::kCorca));
  AgentState nearer = movingNeighbour(shared - Vec2(0.2, 0.0), shared, Vec2(1.0, 0.0));
  Inbox inbox;
  inbox.states = {&nearer};
  const Decision d = agent.decide(*world, 0, SelfState{position, Vec2::Zero()}, inbox);
  EXPECT_TRUE(d.waypoint.isApprox(shared));
  EXPECT_GT(d.preferredVelocity.x(), 0.4);  // away from the nearer one, not towards the waypoint
  EXPECT_NEAR(d.preferredVelocity.norm(), 0.5 * world->params.maxSpeed, 1e-9);

  nearer.position = shared + Vec2(1.3, 0.3);  // behind this agent now: it goes first
  const Decision first = agent.decide(*world, 1, SelfState{position, Vec2::Zero()}, inbox);
  EXPECT_LT(first.preferredVelocity.x(), -0.5);

  nearer.position = shared - Vec2(0.2, 0.0);
  nearer.waypoint = grid.centre({0, 0});  // another way: nothing to give way for
  const Decision own = agent.decide(*world, 2, SelfState{position, Vec2::Zero()}, inbox);
  EXPECT_LT(own.preferredVelocity.x(), -0.5);
}

TEST(CorcaScenario, PlainOrcaDoesNotYield) {
  const Grid grid = test::gridFromRows(std::vector<std::string>(7, std::string(7, '.')));
  Params params;
  const StaticWorld world(grid, params);
  const Vec2 goal = grid.centre({3, 3});
  Agent parked(0, goal, AgentPlan{{goal}, {}, {}}, behaviourOf(Algorithm::kOrca));
  AgentState other;
  other.id = 1;
  other.position = grid.centre({5, 3});
  other.waypoint = goal;
  Inbox inbox;
  inbox.states = {&other};
  EXPECT_LT(parked.decide(world, 0, SelfState{goal, Vec2::Zero()}, inbox).preferredVelocity.norm(),
            1e-9);
}

// Warehouse aisles: one-cell aisles meet at one-cell crossings. An agent waiting for the aisle
// another one is leaving stands in the crossing that agent must pass; with no room beside it,
// it has to back away or both are stuck face to face.
TEST(CorcaScenario, AgentWaitingInAOneCellAisleBacksAwayForTheOneLeaving) {
  const Grid grid = test::gridFromRows({
      "@@@@@@@@@@@@@@",
      "@@@@@@@.@@@@@@",
      "@@@@@@@.@@@@@@",
      "@............@",
      "@@@@@@@.@@@@@@",
      "@@@@@@@.@@@@@@",
      "@@@@@@@@@@@@@@",
  });
  // The first leaves the west aisle at the crossing and turns north; the second comes from the
  // east, reaches the crossing first and waits there for the west aisle.
  const std::vector<AgentTask> tasks = {{grid.centre({1, 3}), grid.centre({7, 1}), 2},
                                        {grid.centre({10, 3}), grid.centre({1, 3}), 3}};
  EXPECT_EQ(runToEnd(grid, Algorithm::kCorca, tasks), StopReason::kSolved);
}

// An agent waiting at a one-cell opening, pressed against the wall beside it with its disc reaching
// into the opening, while the agent granted the opening before it pushes from behind: where it
// stands there is no room to either side, but its cell has room. It must step aside into its cell;
// backing ahead of the pusher walks it into the mouth it may not cross, and both stay jammed.
TEST(CorcaScenario, AgentWaitingBesideAMouthStepsAsideForTheOneGrantedBehindIt) {
  const Grid grid = test::twoRoomsWithADoor();
  auto world = corcaWorld(grid);
  const Vec2 pusherAt(2.95, 3.45);
  const Vec2 waiterAt(3.95, 3.6);
  const std::vector<AgentTask> tasks = {{pusherAt, grid.centre({7, 3}), 2},
                                        {waiterAt, grid.centre({7, 1}), 3}};
  const FleetPlan plan = preprocess(*world, tasks);
  ASSERT_EQ(plan.agents[1].traversals.size(), 1u);
  const Traversal& opening = plan.agents[1].traversals[0];
  Agent waiter(1, tasks[1].goal, plan.agents[1], behaviourOf(Algorithm::kCorca));

  AgentState pusher;
  pusher.id = 0;
  pusher.position = pusherAt;
  pusher.preferredVelocity = Vec2(1.0, 0.0);
  pusher.waypoint = grid.centre({7, 3});
  Inbox inbox;
  inbox.states = {&pusher};
  const Decision claim = waiter.decide(*world, 0, SelfState{waiterAt, Vec2::Zero()}, inbox);
  ASSERT_TRUE(claim.token.has_value());

  // Next step the waiter hears the pusher's grant, from an earlier claim, and its own claim.
  LocalBus bus(9.0, 7.0, world->params.observationRange);
  const auto direction = static_cast<std::int8_t>(opening.direction);
  bus.publish(CorridorToken{0, opening.corridor, direction, -1, TokenStatus::kGranted});
  bus.publish(*claim.token);
  bus.advance();
  inbox.claims = &bus;
  const Decision wait = waiter.decide(*world, 1, SelfState{waiterAt, Vec2::Zero()}, inbox);
  EXPECT_EQ(wait.mode, AgentMode::kDrift);
  EXPECT_GT(wait.preferredVelocity.norm(), 0.5);
  EXPECT_LE(wait.preferredVelocity.x(), 0.0) << "walks into the mouth";
}

// The agent granted the door must get out at the far mouth, where the agents waiting to come the
// other way stand. One standing on its line steps aside while it is still in the room beyond;
// giving way only once it is a body away, they would hold it pressed back into its own queue.
TEST(CorcaScenario, AgentWaitingAtTheFarMouthStepsOffTheLineOfOneComingThrough) {
  const Grid grid = test::twoRoomsWithADoor();
  auto world = corcaWorld(grid);
  const Vec2 waiterAt = grid.centre({5, 3});
  const std::vector<AgentTask> tasks = {{grid.centre({1, 3}), grid.centre({7, 3}), 2},
                                        {waiterAt, grid.centre({1, 1}), 3}};
  const FleetPlan plan = preprocess(*world, tasks);
  ASSERT_EQ(plan.agents[1].traversals.size(), 1u);
  const Traversal& opening = plan.agents[1].traversals[0];

  const auto driftWith = [&](const AgentState& mover) {
    Agent waiter(1, tasks[1].goal, plan.agents[1], behaviourOf(Algorithm::kCorca));
    Inbox inbox;
    inbox.states = {&mover};
    const Decision claim = waiter.decide(*world, 0, SelfState{waiterAt, Vec2::Zero()}, inbox);
    EXPECT_TRUE(claim.token.has_value());
    LocalBus bus(9.0, 7.0, world->params.observationRange);
    deliverOpposite(bus, opening, CorridorToken{0, -1, 0, -1, TokenStatus::kGranted}, claim);
    inbox.claims = &bus;
    return waiter.decide(*world, 1, SelfState{waiterAt, Vec2::Zero()}, inbox);
  };

  AgentState mover;  // granted, two cells before the door, out of pushing reach
  mover.id = 0;
  mover.position = Vec2(2.9, 3.5);
  mover.preferredVelocity = Vec2(1.0, 0.0);
  mover.waypoint = grid.centre({4, 3});
  const Decision aside = driftWith(mover);
  EXPECT_EQ(aside.mode, AgentMode::kDrift);
  EXPECT_GT(std::abs(aside.preferredVelocity.y()), 0.5);
  EXPECT_LT(std::abs(aside.preferredVelocity.x()), 1e-9);

  mover.waypoint = grid.centre({2, 1});  // heading elsewhere: no reason to move
  EXPECT_EQ(driftWith(mover).preferredVelocity, Vec2::Zero());
}

// A waiting agent pushed off the spot where it began to wait drifts back to it only with nobody on
// the move nearby. Drifting back, claimants at a warehouse crossing crept up on the agent granted
// the aisle, whose ORCA then held it short of the crossing's centre for good.
TEST(CorcaScenario, WaitingAgentDriftsBackOnlyWithNobodyOnTheMoveNearby) {
  const Grid grid = test::twoRoomsWithADoor();
  auto world = corcaWorld(grid);
  const Vec2 origin(3.45, 3.5);
  const std::vector<AgentTask> tasks = {{Vec2(1.5, 3.5), grid.centre({1, 1}), 2},
                                        {origin, grid.centre({7, 3}), 3}};
  const FleetPlan plan = preprocess(*world, tasks);
  ASSERT_EQ(plan.agents[1].traversals.size(), 1u);
  const Traversal& opening = plan.agents[1].traversals[0];

  const auto driftAfterPush = [&](const std::vector<const AgentState*>& seen) {
    Agent waiter(1, tasks[1].goal, plan.agents[1], behaviourOf(Algorithm::kCorca));
    Inbox inbox;
    inbox.states = seen;
    const Decision claim = waiter.decide(*world, 0, SelfState{origin, Vec2::Zero()}, inbox);
    EXPECT_TRUE(claim.token.has_value());
    // An agent of the other side holds the opening: the waiter waits, here first.
    LocalBus bus(9.0, 7.0, world->params.observationRange);
    const CorridorToken inside{7, -1, 0, -1, TokenStatus::kEntered};
    deliverOpposite(bus, opening, inside, claim);
    inbox.claims = &bus;
    EXPECT_EQ(waiter.decide(*world, 1, SelfState{origin, Vec2::Zero()}, inbox).mode,
              AgentMode::kDrift);
    deliverOpposite(bus, opening, inside, claim);
    const Vec2 pushedTo = origin - Vec2(0.6, 0.0);
    return waiter.decide(*world, 2, SelfState{pushedTo, Vec2::Zero()}, inbox);
  };

  const Decision alone = driftAfterPush({});
  EXPECT_EQ(alone.mode, AgentMode::kDrift);
  EXPECT_GT(alone.preferredVelocity.x(), 0.0) << "drifts back to where it began to wait";

  // Another agent on its way, leaving: it pushes nobody, but is close enough to be crept up on.
  AgentState leaving;
  leaving.id = 0;
  leaving.position = Vec2(1.5, 3.5);
  leaving.preferredVelocity = Vec2(0.0, -1.0);
  leaving.waypoint = grid.centre({1, 1});
  const Decision beside = driftAfterPush({&leaving});
  EXPECT_EQ(beside.mode, AgentMode::kDrift);
  EXPECT_EQ(beside.preferredVelocity, Vec2::Zero());
}

// Neighbouring goals in one corridor, reached in the wrong order: the agent bound for the nearer
// goal gets there first, and the other must pass it. Parked in the corridor, the first clears out
// for the second's claim and comes back after it, instead of the two swapping places back and
// forth for good.
TEST(CorcaScenario, NeighbouringGoalsInACorridorReachedInTheWrongOrderAreBothReached) {
  const Grid grid = test::twoRooms();
  const std::vector<AgentTask> tasks = {{grid.centre({14, 3}), grid.centre({11, 3}), 2},
                                        {grid.centre({17, 1}), grid.centre({9, 3}), 3}};
  EXPECT_EQ(runToEnd(grid, Algorithm::kCorca, tasks), StopReason::kSolved);
}

}  // namespace
}  // namespace corca
