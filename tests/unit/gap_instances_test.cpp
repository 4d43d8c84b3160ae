#include "common/map/gap_instances.h"

#include <gtest/gtest.h>

#include <charconv>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "common/map/input_error.h"
#include "common/map/movingai.h"
#include "common/map/validate.h"
#include "io/map_files.h"
#include "tests/unit/test_grids.h"

namespace corca {
namespace {

Grid gapMap() {
  return io::loadMapFile(test::kDataDir + "maps/gap-64-64.map", 1.0);
}

std::vector<std::string> splitOn(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string part; std::getline(in, part, sep);) out.push_back(part);
  return out;
}

double toDouble(const std::string& s) {
  double v = 0.0;
  std::from_chars(s.data(), s.data() + s.size(), v);
  return v;
}

void expectGapError(const Grid& grid, int agents, const std::string& needle) {
  try {
    generateGapScenario(grid, agents, 1, "tiny.map");
    ADD_FAILURE() << "expected an InputError containing '" << needle << "'";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "tiny.map");
    EXPECT_NE(e.message().find(needle), std::string::npos) << e.what();
  }
}

TEST(GapInstances, ValidOnTheGapMapAndAlternatingSides) {
  const Grid grid = gapMap();
  const Scenario s = generateGapScenario(grid, 250, 7, "gap-64-64.map");
  ASSERT_EQ(s.agents.size(), 250u);
  EXPECT_EQ(s.mapName, "gap-64-64.map");
  EXPECT_EQ(s.mapWidth, 64);
  EXPECT_EQ(s.mapHeight, 64);
  EXPECT_NO_THROW(validateInstance(grid, s, 0.3, test::kDataDir + "maps/gap-64-64.map"));
  const double wallX = 32.0;
  for (std::size_t i = 0; i < s.agents.size(); ++i) {
    const AgentTask& a = s.agents[i];
    const bool left = i % 2 == 0;
    EXPECT_EQ(a.start.x() < wallX, left) << i;
    EXPECT_EQ(a.goal.x() > wallX + 1.0, left) << i;
    EXPECT_EQ(a.sourceLine, static_cast<int>(i) + 2);
    EXPECT_EQ(grid.centre(grid.cellAt(a.start)), a.start);
  }
}

TEST(GapInstances, DeterministicAndPrefixStable) {
  const Grid grid = gapMap();
  const Scenario a = generateGapScenario(grid, 250, 42, "gap-64-64.map");
  const Scenario b = generateGapScenario(grid, 250, 42, "gap-64-64.map");
  const Scenario small = generateGapScenario(grid, 11, 42, "gap-64-64.map");
  const Scenario other = generateGapScenario(grid, 250, 43, "gap-64-64.map");
  bool differs = false;
  for (std::size_t i = 0; i < a.agents.size(); ++i) {
    EXPECT_EQ(a.agents[i].start, b.agents[i].start);
    EXPECT_EQ(a.agents[i].goal, b.agents[i].goal);
    differs = differs || a.agents[i].start != other.agents[i].start;
  }
  for (std::size_t i = 0; i < small.agents.size(); ++i) {
    EXPECT_EQ(small.agents[i].start, a.agents[i].start) << i;
    EXPECT_EQ(small.agents[i].goal, a.agents[i].goal) << i;
  }
  EXPECT_TRUE(differs);
}

TEST(GapInstances, FillsEverySideCellWhenAsked) {
  // Six free cells a side, all connected through the gap at (3, 1); 12 agents use every cell
  // once as a start and once as a goal.
  const Grid tiny = parseMovingAiMap(
      "type octile\nheight 3\nwidth 7\nmap\n...@...\n.......\n@@@@@@@\n", "tiny.map");
  const Scenario s = generateGapScenario(tiny, 12, 3, "tiny.map");
  EXPECT_NO_THROW(validateInstance(tiny, s, 0.3, "tiny.map"));
  expectGapError(tiny, 13, "left side has 6");
}

TEST(GapInstances, RejectsMapWithoutOrWithSeveralWalls) {
  const Grid open = parseMovingAiMap("type octile\nheight 2\nwidth 3\nmap\n...\n...\n", "o.map");
  expectGapError(open, 2, "no column has exactly one free cell");
  const Grid twoWalls =
      parseMovingAiMap("type octile\nheight 2\nwidth 5\nmap\n.@.@.\n.....\n", "o.map");
  expectGapError(twoWalls, 2, "columns 1 and 3");
}

TEST(GapInstances, RejectsNonPositiveAgentCount) {
  const Grid tiny = parseMovingAiMap("type octile\nheight 2\nwidth 3\nmap\n.@.\n...\n", "t.map");
  expectGapError(tiny, 0, "positive");
}

TEST(FormatMovingAiScen, RoundTripsThroughTheParser) {
  const Grid grid = gapMap();
  const Scenario s = generateGapScenario(grid, 250, 5, "gap-64-64.map");
  const std::string text = formatMovingAiScen(s, grid);
  EXPECT_EQ(text.rfind("version 1\n", 0), 0u);
  const Scenario back = parseMovingAiScen(text, "gap.scen", grid.cellSize());
  EXPECT_EQ(back.mapName, s.mapName);
  EXPECT_EQ(back.mapWidth, s.mapWidth);
  EXPECT_EQ(back.mapHeight, s.mapHeight);
  ASSERT_EQ(back.agents.size(), s.agents.size());
  for (std::size_t i = 0; i < s.agents.size(); ++i) {
    EXPECT_EQ(back.agents[i].start, s.agents[i].start) << i;
    EXPECT_EQ(back.agents[i].goal, s.agents[i].goal) << i;
    EXPECT_EQ(back.agents[i].sourceLine, s.agents[i].sourceLine) << i;
  }
}

TEST(FormatMovingAiScen, UsesTheGridCellSize) {
  const std::string map = "type octile\nheight 1\nwidth 3\nmap\n...\n";
  const Grid grid = parseMovingAiMap(map, "line.map", 2.0);
  Scenario s;
  s.source = "s";
  s.mapName = "line.map";
  s.mapWidth = 3;
  s.mapHeight = 1;
  s.agents.push_back(AgentTask{Vec2(1.0, 1.0), Vec2(5.0, 1.0), 2});
  EXPECT_EQ(formatMovingAiScen(s, grid), "version 1\n0\tline.map\t3\t1\t0\t0\t2\t0\t2.00000000\n");
}

TEST(FormatMovingAiScen, OptimalLengthsMatchTheBenchmark) {
  // The benchmark's column 9 is the octile length without corner cutting; matching it on a map
  // with many narrow doors checks the search rather than the formatting.
  const Grid grid = io::loadMapFile(test::kDataDir + "maps/room-32-32-4.map", 1.0);
  const std::string path = test::kDataDir + "scens/room-32-32-4-random-1.scen";
  const Scenario first = takeFirstAgents(io::loadScenarioFile(path, 1.0), 60);
  const std::vector<std::string> ours = splitOn(formatMovingAiScen(first, grid), '\n');

  std::ifstream in(path);
  std::vector<std::string> theirs;
  for (std::string line; std::getline(in, line);) theirs.push_back(line);
  ASSERT_GT(theirs.size(), 61u);
  for (std::size_t i = 1; i <= 60; ++i) {
    const std::vector<std::string> a = splitOn(ours[i], '\t');
    const std::vector<std::string> b = splitOn(theirs[i], '\t');
    ASSERT_EQ(a.size(), 9u);
    ASSERT_EQ(b.size(), 9u);
    EXPECT_NEAR(toDouble(a[8]), toDouble(b[8]), 1e-6) << "line " << i + 1;
    EXPECT_EQ(a[0], b[0]) << "bucket, line " << i + 1;
    for (int c = 1; c < 8; ++c) EXPECT_EQ(a[c], b[c]) << "line " << i + 1 << " column " << c + 1;
  }
}

TEST(FormatMovingAiScen, RejectsUnreachableGoal) {
  const Grid grid = parseMovingAiMap("type octile\nheight 1\nwidth 3\nmap\n.@.\n", "w.map");
  Scenario s;
  s.source = "w.scen";
  s.mapName = "w.map";
  s.mapWidth = 3;
  s.mapHeight = 1;
  s.agents.push_back(AgentTask{Vec2(0.5, 0.5), Vec2(2.5, 0.5), 4});
  try {
    formatMovingAiScen(s, grid);
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "w.scen");
    EXPECT_EQ(e.line(), 4);
    EXPECT_NE(e.message().find("agent 0"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace corca
