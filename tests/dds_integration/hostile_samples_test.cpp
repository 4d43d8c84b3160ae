// Incoming samples checked (issue 24, item 3): a process that writes, every step, bundles no
// agent may use (a block the run does not have; bundles under real blocks' keys whose states are
// not finite, off the map, teleported or of agents outside the block) changes nothing in a
// lock-step run: the result is the in-process one, and the dropped states are counted.
#include <gtest/gtest.h>

#include "dds_process.h"

namespace corca::it {
namespace {

const std::string kHostileSender = CORCA_ROGUE_BIN;

TEST(HostileSamples, BundlesNoAgentMayUseChangeNothingAndAreCounted) {
  constexpr int kDomain = 184;
  DomainGuard guard(kDomain);
  TempDir dir("hostile");
  const Instance instance{"gap-64-64.map", "gap/gap-64-64-1.scen", 6, "corca", 0};
  const Output inProcess = runToEnd(concat({kCorca, "run", "--json"}, instance.args()), dir, "run");
  ASSERT_EQ(inProcess.code, 0) << inProcess.err;
  const auto expected = parseResult(inProcess.out);
  ASSERT_TRUE(expected.has_value()) << inProcess.out;

  Child rogue({kHostileSender, "--hostile", "--domain", std::to_string(kDomain), "--seconds", "40"},
              dir / "rogue.out", dir / "rogue.err");
  const Output launch =
      runToEnd(launchArgs(instance, kDomain, {"--agents-per-process", "2"}), dir, "launch");
  EXPECT_EQ(rogue.exitCode(kProcessTimeout), 0) << rogue.stderr_text();
  ASSERT_EQ(launch.code, 0) << launch.out << launch.err;
  const auto got = parseResult(launch.out);
  ASSERT_TRUE(got.has_value()) << launch.out;
  EXPECT_EQ(got->steps(), expected->steps());
  EXPECT_DOUBLE_EQ(got->flowtime(), expected->flowtime());
  EXPECT_EQ(got->arrived(), expected->arrived());
  EXPECT_EQ(got->collisions_agent(), expected->collisions_agent());
  EXPECT_GT(got->samples_rejected(), 0) << launch.out;
  EXPECT_NE(rogue.stdout_text().find("hostile bundles"), std::string::npos) << rogue.stdout_text();
  EXPECT_EQ(rogue.stdout_text().find("sent 0 "), std::string::npos) << rogue.stdout_text();
}

}  // namespace
}  // namespace corca::it
