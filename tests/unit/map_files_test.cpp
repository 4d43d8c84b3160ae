#include "io/map_files.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <functional>
#include <string>

#include "common/map/input_error.h"
#include "tests/unit/expect_input_error.h"
#include "tests/unit/test_grids.h"

namespace corca {
namespace {

using test::expectInputError;

// A fresh directory per test so parallel ctest runs never share files.
class MapFilesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::temp_directory_path() /
           ("corca_map_files_" + std::to_string(::getpid()) + "_" + info->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& text) {
    const std::string path = (dir_ / name).string();
    io::writeTextFile(path, text);
    return path;
  }

  std::filesystem::path dir_;
};

TEST_F(MapFilesTest, LoadsARealMapAndScenario) {
  const Grid g = io::loadMapFile(test::kDataDir + "maps/room-32-32-4.map", 0.5);
  EXPECT_EQ(g.width(), 32);
  EXPECT_DOUBLE_EQ(g.cellSize(), 0.5);
  const Scenario s = io::loadScenarioFile(test::kDataDir + "scens/room-32-32-4-random-1.scen", 0.5);
  EXPECT_EQ(s.source, test::kDataDir + "scens/room-32-32-4-random-1.scen");
  ASSERT_FALSE(s.agents.empty());
  EXPECT_EQ(s.agents[0].start, Vec2(10.75, 7.25));
}

TEST_F(MapFilesTest, MissingFileIsAnInputError) {
  const std::string path = (dir_ / "nope.map").string();
  expectInputError([&] { io::loadMapFile(path, 1.0); }, path, 0,
                   "cannot read file: No such file or directory");
  const std::string scen = (dir_ / "nope.scen").string();
  expectInputError([&] { io::loadScenarioFile(scen, 1.0); }, scen, 0, "cannot read file");
}

TEST_F(MapFilesTest, DirectoryIsAnInputError) {
  const std::string path = (dir_ / "sub.map").string();
  std::filesystem::create_directory(path);
  expectInputError([&] { io::loadMapFile(path, 1.0); }, path, 0, "cannot read file");
}

TEST_F(MapFilesTest, ParseErrorsNameThePath) {
  const std::string path = write("bad.map", "type octile\nheight 1\nwidth 2\nmap\n.?\n");
  expectInputError([&] { io::loadMapFile(path, 1.0); }, path, 5, "column 2");
}

TEST_F(MapFilesTest, LoadsCorcaScenarioFormat) {
  const std::string text =
      "# continuous positions in metres\n"
      "map: \"rooms.map\"\n"
      "map_width: 10\n"
      "map_height: 6\n"
      "agent { start { x: 1.25 y: 1.5 } goal { x: 4.5 y: 4.75 } }\n"
      "agent {\n"
      "  start { x: 2.5 y: 1.5 }\n"
      "  goal { x: 1.5 y: 4.5 }\n"
      "}\n";
  for (const char* name : {"s.scenario", "s.pbtxt"}) {
    const std::string path = write(name, text);
    const Scenario s = io::loadScenarioFile(path, 2.0);  // metres: the cell size is not applied
    EXPECT_EQ(s.source, path);
    EXPECT_EQ(s.mapName, "rooms.map");
    EXPECT_EQ(s.mapWidth, 10);
    EXPECT_EQ(s.mapHeight, 6);
    ASSERT_EQ(s.agents.size(), 2u);
    EXPECT_EQ(s.agents[0].start, Vec2(1.25, 1.5));
    EXPECT_EQ(s.agents[0].goal, Vec2(4.5, 4.75));
    EXPECT_EQ(s.agents[0].sourceLine, 1);
    EXPECT_EQ(s.agents[1].start, Vec2(2.5, 1.5));
    EXPECT_EQ(s.agents[1].sourceLine, 2);
  }
}

TEST_F(MapFilesTest, CorcaScenarioSyntaxErrorCarriesTheLine) {
  const std::string path =
      write("s.scenario", "map: \"a.map\"\nmap_width: 10\nmap_height: six\nagent {}\n");
  expectInputError([&] { io::loadScenarioFile(path, 1.0); }, path, 3, "column");
}

TEST_F(MapFilesTest, CorcaScenarioUnknownFieldCarriesTheLine) {
  const std::string path =
      write("s.pbtxt", "map: \"a.map\"\nmap_width: 10\nmap_height: 6\nagents {}\n");
  expectInputError([&] { io::loadScenarioFile(path, 1.0); }, path, 4, "agents");
}

TEST_F(MapFilesTest, CorcaScenarioRequiresMapAndSize) {
  const std::string noMap = write("a.scenario", "map_width: 10\nmap_height: 6\n");
  expectInputError([&] { io::loadScenarioFile(noMap, 1.0); }, noMap, 0, "'map'");
  const std::string noSize = write("b.scenario", "map: \"a.map\"\nmap_width: 10\n");
  expectInputError([&] { io::loadScenarioFile(noSize, 1.0); }, noSize, 0, "map_height");
}

TEST_F(MapFilesTest, CorcaScenarioAgentNeedsStartAndGoal) {
  const std::string path = write("s.scenario",
                                 "map: \"a.map\" map_width: 3 map_height: 3\n"
                                 "agent { start { x: 0.5 y: 0.5 } goal { x: 1.5 y: 1.5 } }\n"
                                 "agent { start { x: 2.5 y: 2.5 } }\n");
  expectInputError([&] { io::loadScenarioFile(path, 1.0); }, path, 0, "agent 1 has no goal");
}

TEST_F(MapFilesTest, UnknownScenarioExtension) {
  const std::string path = write("s.txt", "version 1\n");
  expectInputError([&] { io::loadScenarioFile(path, 1.0); }, path, 0, ".scen");
}

TEST_F(MapFilesTest, WriteTextFileRoundTripsAndReportsFailure) {
  const std::string path = write("m.map", "type octile\nheight 1\nwidth 1\nmap\n.\n");
  EXPECT_EQ(io::loadMapFile(path, 1.0).cellCount(), 1);
  const std::string bad = (dir_ / "missing-dir" / "x.txt").string();
  try {
    io::writeTextFile(bad, "x");
    ADD_FAILURE() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace corca
