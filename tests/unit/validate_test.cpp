#include "common/map/validate.h"

#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "common/map/input_error.h"
#include "common/map/movingai.h"
#include "io/map_files.h"
#include "tests/unit/expect_input_error.h"

namespace corca {
namespace {

using test::expectInputError;

// Two rooms with no passage between them; the right one has a pillar at (7, 2).
const Grid& rooms() {
  static const Grid grid = parseMovingAiMap(
      "type octile\nheight 6\nwidth 10\nmap\n"
      "@@@@@@@@@@\n"
      "@....@...@\n"
      "@....@.@.@\n"
      "@....@...@\n"
      "@....@@@@@\n"
      "@@@@@@@@@@\n",
      "rooms.map");
  return grid;
}

constexpr double kRadius = 0.3;

Vec2 centre(int x, int y) {
  return Vec2(x + 0.5, y + 0.5);
}

// Agent i gets line 10 + i so line numbers and agent indices never coincide by accident.
Scenario roomsScenario(const std::vector<std::pair<Vec2, Vec2>>& tasks) {
  Scenario s;
  s.source = "rooms.scen";
  s.mapName = "rooms.map";
  s.mapWidth = 10;
  s.mapHeight = 6;
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    s.agents.push_back(AgentTask{tasks[i].first, tasks[i].second, 10 + static_cast<int>(i)});
  }
  return s;
}

Scenario cleanScenario() {
  return roomsScenario(
      {{centre(1, 1), centre(4, 4)}, {centre(2, 1), centre(1, 4)}, {centre(6, 1), centre(8, 3)}});
}

void expectInvalid(const Scenario& s, int line, const std::vector<std::string>& needles,
                   const std::string& mapFile = "rooms.map", double radius = kRadius,
                   const Grid& grid = rooms()) {
  expectInputError([&] { validateInstance(grid, s, radius, mapFile); }, "rooms.scen", line,
                   needles);
}

TEST(TakeFirstAgents, KeepsThePrefix) {
  const Scenario s = takeFirstAgents(cleanScenario(), 2);
  ASSERT_EQ(s.agents.size(), 2u);
  EXPECT_EQ(s.agents[1].sourceLine, 11);
  EXPECT_EQ(s.mapName, "rooms.map");
  EXPECT_EQ(takeFirstAgents(cleanScenario(), 3).agents.size(), 3u);
}

TEST(TakeFirstAgents, RejectsNonPositiveCount) {
  expectInputError([] { takeFirstAgents(cleanScenario(), 0); }, "rooms.scen", 0, "positive");
  expectInputError([] { takeFirstAgents(cleanScenario(), -5); }, "rooms.scen", 0, "-5");
}

TEST(TakeFirstAgents, RejectsMoreThanTheFileHolds) {
  Scenario big;
  big.source = "big.scen";
  big.agents.resize(200);
  expectInputError([&] { takeFirstAgents(big, 300); }, "big.scen", 0,
                   "asked for 300 agents but the scenario holds 200");
}

TEST(ValidateInstance, AcceptsACleanInstance) {
  EXPECT_NO_THROW(validateInstance(rooms(), cleanScenario(), kRadius, "rooms.map"));
  // The directory of the map file is irrelevant, and an empty name skips the name check.
  EXPECT_NO_THROW(validateInstance(rooms(), cleanScenario(), kRadius, "some/dir/rooms.map"));
  EXPECT_NO_THROW(validateInstance(rooms(), cleanScenario(), kRadius, ""));
}

TEST(ValidateInstance, TouchingIsNotCloserThan) {
  // Radius 0.5 at cell centres touches walls and neighbours exactly: allowed.
  const Scenario s = roomsScenario({{centre(1, 1), centre(4, 4)}, {centre(2, 1), centre(4, 3)}});
  EXPECT_NO_THROW(validateInstance(rooms(), s, 0.5, "rooms.map"));
}

TEST(ValidateInstance, RejectsEmptyScenario) {
  expectInvalid(roomsScenario({}), 0, {"no agents"});
}

TEST(ValidateInstance, RejectsMapNameMismatch) {
  expectInvalid(cleanScenario(), 10, {"rooms.map", "other.map"}, "maps/other.map");
}

TEST(ValidateInstance, RejectsMapSizeMismatch) {
  Scenario s = cleanScenario();
  s.mapWidth = 11;
  expectInvalid(s, 10, {"11x6", "10x6"});
  s.mapWidth = 10;
  s.mapHeight = 7;
  expectInvalid(s, 10, {"10x7"});
}

TEST(ValidateInstance, RejectsStartOutsideTheMap) {
  Scenario s = cleanScenario();
  s.agents[1].start = Vec2(-0.5, 1.5);
  expectInvalid(s, 11, {"agent 1", "start", "outside"});
}

TEST(ValidateInstance, RejectsGoalOutsideTheMap) {
  Scenario s = cleanScenario();
  s.agents[2].goal = Vec2(8.5, 6.0);
  expectInvalid(s, 12, {"agent 2", "goal", "outside"});
}

TEST(ValidateInstance, RejectsStartOnBlockedCell) {
  Scenario s = cleanScenario();
  s.agents[1].start = centre(5, 2);
  expectInvalid(s, 11, {"agent 1", "start", "blocked cell (5, 2)"});
}

TEST(ValidateInstance, RejectsGoalOnBlockedCell) {
  Scenario s = cleanScenario();
  s.agents[2].goal = centre(7, 2);
  expectInvalid(s, 12, {"agent 2", "goal", "blocked cell (7, 2)"});
}

TEST(ValidateInstance, RejectsStartTooCloseToBlockedCell) {
  Scenario s = cleanScenario();
  s.agents[0].start = Vec2(1.2, 1.6);  // 0.2 from the wall cell (0, 1)
  expectInvalid(s, 10, {"agent 0", "start", "closer than the radius", "blocked cell (0, 1)"});
}

TEST(ValidateInstance, RejectsGoalTooCloseDiagonallyToBlockedCell) {
  Scenario s = cleanScenario();
  // Free on both axes' neighbours but 0.28 from the pillar's corner (7, 2).
  s.agents[2].goal = Vec2(6.8, 1.8);
  expectInvalid(s, 12, {"agent 2", "goal", "blocked cell (7, 2)"});
}

TEST(ValidateInstance, RejectsPointTooCloseToTheMapBorder) {
  const Grid open = parseMovingAiMap("type octile\nheight 2\nwidth 3\nmap\n...\n...\n", "o.map");
  Scenario s;
  s.source = "rooms.scen";
  s.mapName = "o.map";
  s.mapWidth = 3;
  s.mapHeight = 2;
  s.agents.push_back(AgentTask{centre(0, 0), Vec2(2.5, 1.9), 2});
  expectInvalid(s, 2, {"agent 0", "goal", "map border"}, "o.map", kRadius, open);
}

TEST(ValidateInstance, RejectsCloseStartsNamingBothAgents) {
  Scenario s = cleanScenario();
  s.agents[2].start = Vec2(1.5, 2.0);  // 0.5 from agent 0's start, 1.1 from agent 1's
  s.agents[2].goal = centre(3, 2);
  expectInvalid(s, 12, {"agent 0", "agent 2", "starts"});
}

TEST(ValidateInstance, RejectsCloseGoalsNamingBothAgents) {
  Scenario s = cleanScenario();
  s.agents[1].goal = Vec2(4.3, 4.3);  // 0.28 from agent 0's goal
  expectInvalid(s, 11, {"agent 0", "agent 1", "goals"});
}

TEST(ValidateInstance, RejectsIdenticalStartsEvenWithZeroRadius) {
  Scenario s = cleanScenario();
  s.agents[1].start = s.agents[0].start;
  expectInvalid(s, 11, {"agent 0", "agent 1", "starts"}, "rooms.map", 0.0);
}

TEST(ValidateInstance, FindsDuplicatesAmongManyAgents) {
  // 1000 starts on a fine lattice, one pair far apart in index but close in space.
  const Grid big = parseMovingAiMap("type octile\nheight 1\nwidth 1\nmap\n.\n", "one.map", 100.0);
  Scenario s;
  s.source = "rooms.scen";
  s.mapName = "one.map";
  s.mapWidth = 1;
  s.mapHeight = 1;
  for (int i = 0; i < 1000; ++i) {
    const Vec2 p(1.0 + (i % 40) * 2.0, 1.0 + (i / 40) * 2.0);
    s.agents.push_back(AgentTask{p, p, i + 2});
  }
  EXPECT_NO_THROW(validateInstance(big, s, 0.5, "one.map"));
  s.agents[987].start = s.agents[3].start + Vec2(0.5, 0.5);
  expectInvalid(s, 989, {"agent 3", "agent 987", "starts"}, "one.map", 0.5, big);
}

TEST(ValidateInstance, RejectsUnreachableGoal) {
  Scenario s = cleanScenario();
  s.agents[1].goal = centre(6, 3);
  expectInvalid(s, 11, {"agent 1", "unreachable"});
}

TEST(ValidateInstance, RealScenarioPrefixIsClean) {
  const std::string data = std::string(CORCA_SOURCE_DIR) + "/data/";
  const Grid grid = io::loadMapFile(data + "maps/random-64-64-10.map", 1.0);
  const Scenario all = io::loadScenarioFile(data + "scens/random-64-64-10-random-1.scen", 1.0);
  const Scenario first = takeFirstAgents(all, 200);
  EXPECT_EQ(first.agents.size(), 200u);
  EXPECT_NO_THROW(validateInstance(grid, first, kRadius, data + "maps/random-64-64-10.map"));
}

}  // namespace
}  // namespace corca
