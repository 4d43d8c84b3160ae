// A run record written by `corca run --record` reads back through `corca inspect` and `corca
// render`, with the sparse waypoint and token updates carried over between frames.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

#include "tests/cli/run_corca.h"

namespace {

using corca::cli_test::Output;
using corca::cli_test::run;

TEST(Record, RunRecordReadsBackThroughInspectAndRender) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("corca-record-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string rec = (dir / "gap.rec").string();
  const std::string png = (dir / "gap.png").string();
  const Output r =
      run("run --map data/maps/gap-64-64.map --scen data/scens/gap/gap-64-64-1.scen --agents 20 "
          "--algo corca --max-steps 400 --record " +
          rec);
  ASSERT_EQ(r.code, 0) << r.text;

  // Frame 300: every agent's row, and agents near the gap hold corridor 0 tokens by then.
  const Output table = run("inspect " + rec + " --frame 300");
  ASSERT_EQ(table.code, 0) << table.text;
  EXPECT_NE(table.text.find("step 300"), std::string::npos) << table.text;
  int rows = 0;
  int tokens = 0;
  std::size_t at = table.text.find('\n', table.text.find("claim_step"));
  while (at != std::string::npos && at + 1 < table.text.size()) {
    const std::size_t end = table.text.find('\n', at + 1);
    const std::string line = table.text.substr(at + 1, end - at - 1);
    if (!line.empty()) ++rows;
    if (line.find(" claim ") != std::string::npos || line.find(" granted ") != std::string::npos ||
        line.find(" inside ") != std::string::npos) {
      ++tokens;
    }
    at = end;
  }
  EXPECT_EQ(rows, 20) << table.text;
  EXPECT_GT(tokens, 0) << table.text;

  const Output picture = run("render " + rec + " --frame 300 -o " + png);
  ASSERT_EQ(picture.code, 0) << picture.text;
  EXPECT_GT(std::filesystem::file_size(png), 1000u);
  std::filesystem::remove_all(dir);
}

TEST(Record, MapfRecordShowsFallbackPhaseAndGroup) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("corca-record-mapf-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string rec = (dir / "gap.rec").string();
  const Output r =
      run("run --map data/maps/gap-64-64.map --scen data/scens/gap/gap-64-64-1.scen --agents 50 "
          "--algo orca-mapf --max-steps 2000 --record " +
          rec);
  ASSERT_EQ(r.code, 0) << r.text;
  // Some frame has members executing a plan; the last frame has the columns at least.
  const Output last = run("inspect " + rec);
  ASSERT_EQ(last.code, 0) << last.text;
  EXPECT_NE(last.text.find("fb_phase"), std::string::npos) << last.text;
  bool executing = false;
  for (int frame = 300; frame <= 2000 && !executing; frame += 100)
    executing =
        run("inspect " + rec + " --frame " + std::to_string(frame)).text.find(" execute ") !=
        std::string::npos;
  EXPECT_TRUE(executing);
  std::filesystem::remove_all(dir);
}

TEST(Record, ForeignFileIsAnInputError) {
  const Output r = run("inspect data/maps/gap-64-64.map");
  EXPECT_EQ(r.code, 3) << r.text;
  EXPECT_NE(r.text.find("gap-64-64.map"), std::string::npos) << r.text;
}

}  // namespace
