// `corca report` end to end: figures and summary from sweep result lines, any algorithm present
// picked up (the -MAPF fields when there), and clear errors for bad input.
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

std::string line(const std::string& algo, int instance, bool success, double flowtime,
                 const std::string& extra = "") {
  return "{\"version\":\"0.1.0\",\"map\":\"gap-64-64.map\",\"scen\":\"gap-64-64-" +
         std::to_string(instance) + ".scen\",\"agents\":10,\"algo\":\"" + algo +
         "\",\"success\":" + (success ? "true" : "false") +
         ",\"flowtime\":" + std::to_string(flowtime) +
         ",\"wall_s\":0.1,\"step_ms_mean\":0.01,\"instance\":" + std::to_string(instance) +
         ",\"sweep_status\":\"ok\"" + extra + "}\n";
}

class ReportTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("corca-report-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(ReportTest, FiguresAndSummaryFromCommittedResults) {
  const fs::path out = dir_ / "report";
  const Output r = run("report docs/results/ablation.jsonl -o " + out.string());
  ASSERT_EQ(r.code, 0) << r.text;
  for (const char* f : {"figure.svg", "figure.png", "ablation.svg", "ablation.png", "summary.md"})
    EXPECT_GT(fs::file_size(out / f), 500u) << f;
  const std::string md = slurp(out / "summary.md");
  EXPECT_NE(md.find("## gap-64-64.map"), std::string::npos) << md;
  EXPECT_NE(md.find("corca-nodrift"), std::string::npos) << md;
  EXPECT_NE(md.find("No result line carries `mapf_calls`"), std::string::npos) << md;
}

TEST_F(ReportTest, MapfFieldsMakeTheMapfCallsTable) {
  const fs::path in = dir_ / "mapf.jsonl";
  std::ofstream(in) << line("orca-mapf", 1, true, 100, ",\"mapf_calls\":4,\"mapf_solve_ms\":2")
                    << line("orca-mapf", 2, false, 0, ",\"mapf_calls\":2,\"mapf_failed\":1")
                    << line("corca-mapf", 1, true, 80, ",\"mapf_calls\":1")
                    << line("corca-mapf", 2, true, 90, ",\"mapf_calls\":0");
  const fs::path out = dir_ / "report";
  const Output r = run("report " + in.string() + " -o " + out.string() + " --formats svg");
  ASSERT_EQ(r.code, 0) << r.text;
  const std::string md = slurp(out / "summary.md");
  // Ours, with the paper's value for Gap at 10 agents beside it.
  EXPECT_NE(md.find("| 10 | 3.00 (0.06) | 0.50 (0.0) |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 10 | 1/2 | 2/2 | 1 |"), std::string::npos) << md;
  EXPECT_TRUE(fs::exists(out / "figure.svg"));
  EXPECT_FALSE(fs::exists(out / "figure.png"));
}

TEST_F(ReportTest, BadInputIsOneClearError) {
  Output r = run("report /nonexistent/results.jsonl -o " + (dir_ / "o").string());
  EXPECT_EQ(r.code, 2) << r.text;
  EXPECT_NE(r.text.find("/nonexistent/results.jsonl"), std::string::npos) << r.text;

  const fs::path junk = dir_ / "junk.jsonl";
  std::ofstream(junk) << "garbage\n";
  r = run("report " + junk.string() + " -o " + (dir_ / "o").string());
  EXPECT_EQ(r.code, 3) << r.text;
  EXPECT_NE(r.text.find("junk.jsonl"), std::string::npos) << r.text;

  // One malformed line among good ones spoils the figures: an error naming file and line, and
  // nothing written (tests/data/bad/cases.txt has the other kinds of bad line).
  const fs::path mixed = dir_ / "mixed.jsonl";
  std::ofstream(mixed) << line("orca", 1, true, 100) << "not json\n";
  r = run("report " + mixed.string() + " -o " + (dir_ / "o").string());
  EXPECT_EQ(r.code, 3) << r.text;
  EXPECT_NE(r.text.find("mixed.jsonl:2:"), std::string::npos) << r.text;
  EXPECT_FALSE(fs::exists(dir_ / "o"));

  r = run("report docs/results/ablation.jsonl --algos fastest -o " + (dir_ / "o").string());
  EXPECT_EQ(r.code, 2) << r.text;
  EXPECT_NE(r.text.find("fastest"), std::string::npos) << r.text;

  r = run("report docs/results/ablation.jsonl --bogus -o " + (dir_ / "o").string());
  EXPECT_EQ(r.code, 2) << r.text;
}

}  // namespace
