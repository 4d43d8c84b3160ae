// Robots of different sizes and speeds in one fleet (issue 21 item 3) from the command line: a
// mixed fleet through the Gap is solved without contact at the true radii, and a saved plan's
// bodies are authoritative (a flag or a scenario that disagrees is refused, exit 3).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "tests/cli/run_corca.h"

namespace corca::cli_test {
namespace {

const std::string kGapMap = "data/maps/gap-64-64.map";
const std::string kMixed = "tests/data/mixed-gap-crossing.scenario";
const std::string kPlain = "tests/data/gap-crossing.scenario";

bool has(const std::string& text, const std::string& needle) {
  return text.find(needle) != std::string::npos;
}

TEST(Bodies, MixedFleetCrossesTheGapWithoutContact) {
  for (const std::string algo : {"orca", "corca", "corca-mapf"}) {
    const Output o = run("run --map " + kGapMap + " --scen " + kMixed + " --agents 6 --algo " +
                         algo + " --json");
    ASSERT_EQ(o.code, 0) << algo << "\n" << o.text;
    EXPECT_TRUE(has(o.text, "\"success\":true")) << algo << "\n" << o.text;
    EXPECT_TRUE(has(o.text, "\"collisions_agent\":0")) << algo << "\n" << o.text;
    EXPECT_TRUE(has(o.text, "\"collisions_obstacle\":0")) << algo << "\n" << o.text;
  }
}

TEST(Bodies, SavedPlanIsAuthoritative) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("corca-bodies-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string plan = (dir / "mixed.plan").string();
  const std::string instance = "--map " + kGapMap + " --agents 6 --algo corca";
  const Output made = run("plan " + instance + " --scen " + kMixed + " --output " + plan);
  ASSERT_EQ(made.code, 0) << made.text;
  const Output same = run("run " + instance + " --scen " + kMixed + " --plan " + plan + " --json");
  EXPECT_EQ(same.code, 0) << same.text;
  EXPECT_TRUE(has(same.text, "\"success\":true")) << same.text;
  // Another default radius than the plan's.
  const Output flag =
      run("run " + instance + " --scen " + kMixed + " --plan " + plan + " --radius 0.25");
  EXPECT_EQ(flag.code, 3) << flag.text;
  EXPECT_TRUE(has(flag.text, "mixed.plan: ")) << flag.text;
  EXPECT_TRUE(has(flag.text, "--radius 0.3, not 0.25")) << flag.text;
  // The same starts and goals with every robot of the default size.
  const Output scenario = run("run " + instance + " --scen " + kPlain + " --plan " + plan);
  EXPECT_EQ(scenario.code, 3) << scenario.text;
  EXPECT_TRUE(has(scenario.text, "agent 0: the plan's radius 0.2")) << scenario.text;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace corca::cli_test
