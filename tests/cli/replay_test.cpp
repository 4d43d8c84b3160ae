// `corca replay` end to end: a page from a fresh record carries the run and nothing from the
// network; --frame pictures come from the same renderer; bad input is one clear error.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "tests/cli/run_corca.h"

namespace {

namespace fs = std::filesystem;

using corca::cli_test::Output;
using corca::cli_test::run;
using corca::cli_test::slurp;

class ReplayTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("corca-replay-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    rec_ = (dir_ / "gap.rec").string();
    const Output r =
        run("run --map data/maps/gap-64-64.map --scen data/scens/gap/gap-64-64-1.scen --agents 20 "
            "--algo corca --max-steps 600 --record " +
            rec_);
    ASSERT_EQ(r.code, 0) << r.text;
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
  std::string rec_;
};

TEST_F(ReplayTest, PageIsSelfContainedAndCarriesTheRun) {
  const std::string html = (dir_ / "gap.html").string();
  const Output r = run("replay " + rec_ + " -o " + html);
  ASSERT_EQ(r.code, 0) << r.text;
  const std::string page = slurp(html);
  EXPECT_NE(page.find("\"map\":\"gap-64-64.map\""), std::string::npos);
  EXPECT_NE(page.find("\"agents\":20"), std::string::npos);
  EXPECT_NE(page.find("\"recordedFrames\":601"), std::string::npos);
  EXPECT_EQ(page.find("@@CORCA_REPLAY_DATA@@"), std::string::npos);
  // Works from disk: nothing is fetched.
  for (const char* remote : {"http://", "https://", "src=", "fetch("})
    EXPECT_EQ(page.find(remote), std::string::npos) << remote;
}

TEST_F(ReplayTest, MaxFramesDecimates) {
  const std::string html = (dir_ / "small.html").string();
  ASSERT_EQ(run("replay " + rec_ + " -o " + html + " --max-frames 100").code, 0);
  const std::string page = slurp(html);
  EXPECT_NE(page.find("\"stride\":7"), std::string::npos);  // ceil(601 / 100)
}

TEST_F(ReplayTest, FramePictureIsTheRenderersPicture) {
  for (const char* ext : {".png", ".svg"}) {
    const fs::path pic = dir_ / (std::string("frame") + ext);
    const fs::path ref = dir_ / (std::string("ref") + ext);
    ASSERT_EQ(run("replay " + rec_ + " --frame 300 -o " + pic.string()).code, 0);
    ASSERT_EQ(run("render " + rec_ + " --frame 300 -o " + ref.string()).code, 0);
    EXPECT_GT(fs::file_size(pic), 1000u);
    EXPECT_EQ(slurp(pic), slurp(ref)) << ext;
  }
}

TEST_F(ReplayTest, BadOutputAndFrameAreUsageErrors) {
  Output r = run("replay " + rec_ + " -o " + (dir_ / "x.txt").string());
  EXPECT_EQ(r.code, 2) << r.text;
  EXPECT_NE(r.text.find("x.txt"), std::string::npos) << r.text;
  r = run("replay " + rec_ + " --frame 5 -o " + (dir_ / "x.html").string());
  EXPECT_EQ(r.code, 2) << r.text;
  r = run("replay " + rec_ + " --frame -3 -o " + (dir_ / "x.png").string());
  EXPECT_EQ(r.code, 2) << r.text;
  // Past the end: names the record and says where it ends.
  r = run("replay " + rec_ + " --frame 99999 -o " + (dir_ / "x.png").string());
  EXPECT_EQ(r.code, 3) << r.text;
  EXPECT_NE(r.text.find("gap.rec"), std::string::npos) << r.text;
  EXPECT_NE(r.text.find("last step 600"), std::string::npos) << r.text;
  EXPECT_FALSE(fs::exists(dir_ / "x.png"));
  r = run("inspect " + rec_ + " --frame 99999");
  EXPECT_EQ(r.code, 3) << r.text;
  EXPECT_NE(r.text.find("last step 600"), std::string::npos) << r.text;
}

TEST_F(ReplayTest, TruncatedRecordIsAnInputErrorNamingIt) {
  const std::string whole = slurp(rec_);
  const fs::path cut = dir_ / "cut.rec";
  std::ofstream(cut, std::ios::binary) << whole.substr(0, whole.size() / 2);
  const Output r = run("replay " + cut.string() + " -o " + (dir_ / "cut.html").string());
  EXPECT_EQ(r.code, 3) << r.text;
  EXPECT_NE(r.text.find("cut.rec"), std::string::npos) << r.text;
  EXPECT_FALSE(fs::exists(dir_ / "cut.html"));
}

// tests/data/records/old-format.rec is a record without routes, corridors and contacts, as
// corca wrote them before the viewer (made by make_old_record.py beside it).
TEST(Replay, RecordWithoutTheViewerFieldsStillPlays) {
  const std::string html =
      (fs::temp_directory_path() / ("corca-old-" + std::to_string(::getpid()) + ".html")).string();
  const Output r = run("replay tests/data/records/old-format.rec -o " + html);
  ASSERT_EQ(r.code, 0) << r.text;
  const std::string page = slurp(html);
  EXPECT_NE(page.find("\"hasRoutes\":false"), std::string::npos);
  EXPECT_NE(page.find("\"agents\":6"), std::string::npos);
  fs::remove(html);
  EXPECT_EQ(run("inspect tests/data/records/old-format.rec --frame 100").code, 0);
}

TEST(Replay, MissingAndForeignRecords) {
  Output r = run("replay /nonexistent/run.rec -o /tmp/x.html");
  EXPECT_EQ(r.code, 2) << r.text;
  EXPECT_NE(r.text.find("/nonexistent/run.rec"), std::string::npos) << r.text;
  r = run("replay data/maps/gap-64-64.map -o /tmp/corca-foreign.html");
  EXPECT_EQ(r.code, 3) << r.text;
  EXPECT_NE(r.text.find("gap-64-64.map"), std::string::npos) << r.text;
}

}  // namespace
