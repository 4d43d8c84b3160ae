// Wall-clock fleets (issue 21, docs/realtime.md): every agent process runs its own loop on the
// steady clock against the real-time world (corca-simhost --clock wall). Real processes on real
// Fast DDS; the assertions are about what happened to the bodies, never about timing.
#include <gtest/gtest.h>

#include "dds_process.h"

namespace corca::it {
namespace {

std::vector<std::string> crossingArgs(int domain, const std::string& algo) {
  return {kCorca,
          "launch",
          "--json",
          "--domain",
          std::to_string(domain),
          "--map",
          map("gap-64-64.map"),
          "--scen",
          kSource + "/tests/data/gap-crossing.scenario",
          "--agents",
          "6",
          "--algo",
          algo,
          "--clock",
          "wall",
          "--speed",
          "5",
          "--agents-per-process",
          "3"};
}

// Six agents crossing the Gap's one-cell opening from both sides, three per process: the
// corridor tokens travel between processes whose loops never wait for each other, under the wall
// clock's default token protocol, the delay-proof handshake (docs/realtime.md).
TEST(WallClock, CrossingTheGapIsSolvedWithoutContactOrConflict) {
  constexpr int kDomain = 193;
  DomainGuard guard(kDomain);
  TempDir dir("wall-crossing");
  const Output o = runToEnd(crossingArgs(kDomain, "corca"), dir, "launch");
  ASSERT_EQ(o.code, 0) << o.out << o.err;
  const auto r = parseResult(o.out);
  ASSERT_TRUE(r) << o.out << o.err;
  EXPECT_TRUE(r->success()) << o.out;
  EXPECT_EQ(r->arrived(), 6);
  EXPECT_EQ(r->collisions_agent(), 0);
  EXPECT_EQ(r->collisions_obstacle(), 0);
  EXPECT_EQ(r->corridor_conflicts(), 0);
  EXPECT_EQ(r->processes(), 2);
  ASSERT_TRUE(r->has_realtime());
  // Both loops reported, and the world integrated the true bodies: the closest two centres
  // stayed apart by the true diameter.
  EXPECT_GE(r->realtime().cycles(), 2 * r->steps() - 20);
  EXPECT_GT(r->realtime().min_separation(), 0.6);
  EXPECT_EQ(r->realtime().world_hz(), 100);
  EXPECT_GT(r->realtime().makespan_cap_s(), 0.0);
  EXPECT_TRUE(awaitDomainEmpty(kDomain).empty()) << describe(domainProcesses(kDomain));
}

// What the wall clock does not run yet is refused up front, naming it, with no process left.
TEST(WallClock, TheMapfFallbackIsRefusedByName) {
  constexpr int kDomain = 194;
  DomainGuard guard(kDomain);
  TempDir dir("wall-mapf");
  const Output o = runToEnd(crossingArgs(kDomain, "corca-mapf"), dir, "launch");
  EXPECT_NE(o.code, 0);
  EXPECT_NE(o.err.find("-MAPF fallback"), std::string::npos) << o.err;
  EXPECT_TRUE(awaitDomainEmpty(kDomain).empty()) << describe(domainProcesses(kDomain));
}

TEST(WallClock, SpeedWithoutAClockThatUsesItIsAUsageError) {
  TempDir dir("wall-speed");
  const Output o = runToEnd({kCorca, "launch", "--map", map("gap-64-64.map"), "--scen",
                             kSource + "/tests/data/gap-crossing.scenario", "--agents", "6",
                             "--speed", "5", "--domain", "195"},
                            dir, "launch");
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("--speed needs --realtime or --clock wall"), std::string::npos) << o.err;
}

// A namespace ROS 2 would refuse is one line naming it, exit 2, before any process joins DDS.
TEST(WallClock, ABadRobotNamespaceIsRefusedByName) {
  TempDir dir("wall-ns");
  for (const std::string& program : {kAgent, kSimHost}) {
    std::vector<std::string> argv = {program,        "--clock",  "wall", "--robot-ns",
                                     "robot{id}/9x", "--domain", "195"};
    if (program == kAgent) argv.insert(argv.begin() + 1, {"--id", "0"});
    const Output o = runToEnd(argv, dir, "ns");
    EXPECT_EQ(o.code, 2) << program;
    EXPECT_NE(o.err.find("--robot-ns"), std::string::npos) << o.err;
    EXPECT_NE(o.err.find("robot0/9x"), std::string::npos) << o.err;
  }
}

}  // namespace
}  // namespace corca::it
