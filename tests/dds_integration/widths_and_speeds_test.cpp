// Robots of different sizes and speeds over DDS (issue 21 item 3): the setup carries the plan's
// bodies to every process, so a lock-step `corca launch` of a mixed fleet gives exactly the
// in-process run. Domain 229 (DDS domain ids stop at 232).
#include <gtest/gtest.h>

#include "dds_process.h"

namespace corca::it {
namespace {

TEST(Bodies, MixedFleetLaunchEqualsInProcess) {
  constexpr int kDomain = 229;
  DomainGuard guard(kDomain);
  TempDir dir("bodies");
  // Small fast and large slow robots through the Gap, two agents per process.
  const Instance instance{"gap-64-64.map", "../../tests/data/mixed-gap-crossing.scenario", 6,
                          "corca", 3000};
  const proto::RunResult reference = runInProcess(instance, dir);
  ASSERT_TRUE(reference.success());
  EXPECT_EQ(reference.collisions_agent(), 0);
  const Output o =
      runToEnd(launchArgs(instance, kDomain, {"--agents-per-process", "2"}), dir, "launch");
  ASSERT_EQ(o.code, 0) << o.out << o.err;
  const auto dds = parseResult(o.out);
  ASSERT_TRUE(dds) << o.out << o.err;
  expectSameRun(*dds, reference);
  EXPECT_TRUE(awaitDomainEmpty(kDomain).empty()) << describe(domainProcesses(kDomain));
}

}  // namespace
}  // namespace corca::it
