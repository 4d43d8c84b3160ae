#include "common/map/movingai.h"

#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "common/map/input_error.h"
#include "io/map_files.h"
#include "tests/unit/expect_input_error.h"

namespace corca {
namespace {

using test::expectInputError;

const std::string kDataDir = std::string(CORCA_SOURCE_DIR) + "/data/";

// Every parser error must name where it happened, so each case checks source, line and wording.
void expectMapError(const std::string& text, int line, const std::string& needle) {
  expectInputError([&] { parseMovingAiMap(text, "bad.map"); }, "bad.map", line, needle);
}

void expectScenError(const std::string& text, int line, const std::string& needle) {
  expectInputError([&] { parseMovingAiScen(text, "bad.scen"); }, "bad.scen", line, needle);
}

const std::string kSmallMap = "type octile\nheight 2\nwidth 4\nmap\n.@GO\nTSW.\n";

TEST(MovingAiMap, ParsesSizeAndEveryCellKind) {
  const Grid g = parseMovingAiMap(kSmallMap, "small.map", 0.5);
  EXPECT_EQ(g.width(), 4);
  EXPECT_EQ(g.height(), 2);
  EXPECT_DOUBLE_EQ(g.cellSize(), 0.5);
  const bool expectedBlocked[2][4] = {{false, true, false, true}, {true, false, true, false}};
  for (int y = 0; y < 2; ++y) {
    for (int x = 0; x < 4; ++x) EXPECT_EQ(g.blocked(Cell{x, y}), expectedBlocked[y][x]) << x << y;
  }
}

TEST(MovingAiMap, ToleratesCrlfMissingFinalNewlineAndTrailingBlankLines) {
  const Grid ref = parseMovingAiMap(kSmallMap, "small.map");
  for (const std::string& text :
       {std::string("type octile\r\nheight 2\r\nwidth 4\r\nmap\r\n.@GO\r\nTSW.\r\n"),
        std::string("type octile\nheight 2\nwidth 4\nmap\n.@GO\nTSW."), kSmallMap + "\n\n"}) {
    const Grid g = parseMovingAiMap(text, "small.map");
    ASSERT_EQ(g.width(), ref.width());
    ASSERT_EQ(g.height(), ref.height());
    for (int i = 0; i < g.cellCount(); ++i) {
      EXPECT_EQ(g.blocked(g.cellOf(i)), ref.blocked(ref.cellOf(i)));
    }
  }
}

TEST(MovingAiMap, RejectsMissingTypeLine) {
  expectMapError("height 2\nwidth 4\nmap\n....\n....\n", 1, "type");
  expectMapError("", 1, "type");
}

TEST(MovingAiMap, RejectsHeaderLinesOutOfOrder) {
  expectMapError("type octile\nwidth 4\nheight 2\nmap\n....\n....\n", 2, "height");
}

TEST(MovingAiMap, RejectsMissingWidthLine) {
  expectMapError("type octile\nheight 2\nmap\n....\n....\n", 3, "width");
}

TEST(MovingAiMap, RejectsMissingMapLine) {
  expectMapError("type octile\nheight 2\nwidth 4\n....\n....\n", 4, "'map'");
}

TEST(MovingAiMap, RejectsNonNumericHeight) {
  expectMapError("type octile\nheight two\nwidth 4\nmap\n....\n....\n", 2, "integer");
  expectMapError("type octile\nheight 2x\nwidth 4\nmap\n....\n....\n", 2, "integer");
}

TEST(MovingAiMap, RejectsNonNumericWidth) {
  expectMapError("type octile\nheight 2\nwidth\nmap\n....\n....\n", 3, "integer");
}

TEST(MovingAiMap, RejectsNonPositiveHeightAndWidth) {
  expectMapError("type octile\nheight 0\nwidth 4\nmap\n", 2, "positive");
  expectMapError("type octile\nheight 2\nwidth -4\nmap\n....\n....\n", 3, "positive");
}

TEST(MovingAiMap, RejectsFewerRowsThanHeight) {
  // The first missing row is line 7; trailing blank lines do not count as rows.
  expectMapError("type octile\nheight 3\nwidth 4\nmap\n....\n....\n\n", 7, "ends after 2 rows");
}

TEST(MovingAiMap, RejectsMoreRowsThanHeight) {
  expectMapError(kSmallMap + "....\n", 7, "more rows");
  expectMapError(kSmallMap + "\n....\n", 8, "more rows");
}

TEST(MovingAiMap, RejectsRaggedRowSayingExpectedAndGot) {
  expectMapError("type octile\nheight 2\nwidth 4\nmap\n....\n.....\n", 6, "has 5 characters");
  expectMapError("type octile\nheight 2\nwidth 4\nmap\n....\n.....\n", 6, "expected 4");
  // An empty line inside the rows is a row of length 0, not the end of the map.
  expectMapError("type octile\nheight 3\nwidth 4\nmap\n....\n\n....\n", 6, "has 0 characters");
}

TEST(MovingAiMap, RejectsUnknownCharacterNamingColumn) {
  expectMapError("type octile\nheight 2\nwidth 4\nmap\n....\n..x.\n", 6, "'x' at column 3");
  expectMapError("type octile\nheight 1\nwidth 2\nmap\n.\t\n", 5, "byte 9 at column 2");
}

TEST(MovingAiMap, RealBenchmarkMapsHaveTheirSizes) {
  struct Expected {
    const char* file;
    int width;
    int height;
  };
  for (const Expected& e : {Expected{"gap-64-64.map", 64, 64},
                            {"random-64-64-10.map", 64, 64},
                            {"random-64-64-20.map", 64, 64},
                            {"room-32-32-4.map", 32, 32},
                            {"warehouse-20-40-10-2-1.map", 321, 123}}) {
    const Grid g = io::loadMapFile(kDataDir + "maps/" + e.file, 1.0);
    EXPECT_EQ(g.width(), e.width) << e.file;
    EXPECT_EQ(g.height(), e.height) << e.file;
  }
}

TEST(MovingAiMap, WarehouseTreesAreBlocked) {
  // The warehouse map draws its obstacles with 'T' instead of '@'.
  const Grid g = io::loadMapFile(kDataDir + "maps/warehouse-20-40-10-2-1.map", 1.0);
  int blocked = 0;
  for (int i = 0; i < g.cellCount(); ++i) blocked += g.blocked(g.cellOf(i)) ? 1 : 0;
  EXPECT_TRUE(g.blocked(Cell{0, 0}));
  EXPECT_GT(blocked, g.width() * 2);
  EXPECT_LT(blocked, g.cellCount());
}

const std::string kScenLine1 = "5\troom.map\t32\t32\t21\t14\t9\t0\t23.65685425";
const std::string kScenLine2 = "9\troom.map\t32\t32\t29\t30\t5\t25\t39.82842712";

TEST(MovingAiScen, ParsesAgentsAtCellCentres) {
  const Scenario s =
      parseMovingAiScen("version 1\n" + kScenLine1 + "\n" + kScenLine2 + "\n", "r.scen", 2.0);
  EXPECT_EQ(s.source, "r.scen");
  EXPECT_EQ(s.mapName, "room.map");
  EXPECT_EQ(s.mapWidth, 32);
  EXPECT_EQ(s.mapHeight, 32);
  ASSERT_EQ(s.agents.size(), 2u);
  EXPECT_EQ(s.agents[0].start, Vec2(43.0, 29.0));
  EXPECT_EQ(s.agents[0].goal, Vec2(19.0, 1.0));
  EXPECT_EQ(s.agents[0].sourceLine, 2);
  EXPECT_EQ(s.agents[1].start, Vec2(59.0, 61.0));
  EXPECT_EQ(s.agents[1].sourceLine, 3);
}

TEST(MovingAiScen, AcceptsVersionOnePointZeroCrlfAndBlankLines) {
  const Scenario s = parseMovingAiScen(
      "version 1.0\r\n" + kScenLine1 + "\r\n\r\n" + kScenLine2 + "\r\n", "r.scen");
  ASSERT_EQ(s.agents.size(), 2u);
  EXPECT_EQ(s.agents[1].sourceLine, 4);  // the blank line 3 still counts
  EXPECT_EQ(s.agents[1].goal, Vec2(5.5, 25.5));
}

TEST(MovingAiScen, ZeroAgentLinesParse) {
  const Scenario s = parseMovingAiScen("version 1\n", "empty.scen");
  EXPECT_TRUE(s.agents.empty());
  EXPECT_EQ(s.source, "empty.scen");
}

TEST(MovingAiScen, RejectsMissingOrWrongVersion) {
  expectScenError(kScenLine1 + "\n", 1, "version 1");
  expectScenError("version 2\n" + kScenLine1 + "\n", 1, "version 1");
  expectScenError("", 1, "version 1");
}

TEST(MovingAiScen, RejectsWrongColumnCount) {
  expectScenError("version 1\n" + kScenLine1 + "\n5\troom.map\t32\t32\t21\t14\t9\t0\n", 3,
                  "expected 9 tab-separated columns, got 8");
  expectScenError("version 1\n5 room.map 32 32 21 14 9 0 23.6\n", 2, "got 1");
}

TEST(MovingAiScen, RejectsNonIntegerCoordinates) {
  expectScenError("version 1\n5\troom.map\t32\t32\t21.5\t14\t9\t0\t23.6\n", 2, "start x");
  expectScenError("version 1\n5\troom.map\t32\t32\t21\t14\t9\tz\t23.6\n", 2, "goal y");
}

TEST(MovingAiScen, RejectsNonIntegerOrNonPositiveSizes) {
  expectScenError("version 1\n5\troom.map\t32x\t32\t21\t14\t9\t0\t23.6\n", 2, "map width");
  expectScenError("version 1\n5\troom.map\t32\t\t21\t14\t9\t0\t23.6\n", 2, "map height");
  expectScenError("version 1\n5\troom.map\t0\t32\t21\t14\t9\t0\t23.6\n", 2, "positive");
}

TEST(MovingAiScen, RejectsLineForAnotherMapOrSize) {
  expectScenError("version 1\n" + kScenLine1 + "\n5\tother.map\t32\t32\t1\t1\t2\t2\t1.4\n", 3,
                  "other.map");
  expectScenError("version 1\n" + kScenLine1 + "\n5\troom.map\t32\t33\t1\t1\t2\t2\t1.4\n", 3,
                  "32x33");
}

TEST(MovingAiScen, RealScenarioParses) {
  const Scenario s = io::loadScenarioFile(kDataDir + "scens/room-32-32-4-random-1.scen", 1.0);
  EXPECT_EQ(s.mapName, "room-32-32-4.map");
  EXPECT_EQ(s.mapWidth, 32);
  EXPECT_EQ(s.mapHeight, 32);
  ASSERT_FALSE(s.agents.empty());
  EXPECT_EQ(s.agents[0].start, Vec2(21.5, 14.5));
  EXPECT_EQ(s.agents.back().sourceLine, static_cast<int>(s.agents.size()) + 1);
}

}  // namespace
}  // namespace corca
