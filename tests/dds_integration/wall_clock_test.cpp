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
// corridor tokens travel between processes whose loops never wait for each other.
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

// The robot interface's parameters reach both sides: the agents command TwistStamped on topics
// of their own naming and take map-frame poses (as from a localiser), the world's bases answer
// on the same topics with the same types, and the robots swap places. Were a side to keep the
// defaults, DDS would match nothing (other topics, other types) and the robots would stay blind.
TEST(WallClock, TheRobotInterfaceParametersReachAgentsAndBases) {
  constexpr int kDomain = 226;
  DomainGuard guard(kDomain);
  TempDir dir("wall-interface");
  const std::string logs = dir / "logs";
  const Output o = runToEnd({kCorca,
                             "launch",
                             "--json",
                             "--domain",
                             std::to_string(kDomain),
                             "--map",
                             map("gap-64-64.map"),
                             "--scen",
                             kSource + "/tests/data/two-robots.scenario",
                             "--agents",
                             "2",
                             "--clock",
                             "wall",
                             "--speed",
                             "5",
                             "--log-level",
                             "info",
                             "--logs",
                             logs,
                             "--robot-ns",
                             "fleet",
                             "--cmd-topic",
                             "cmd_{id}",
                             "--cmd-type",
                             "twist_stamped",
                             "--pose-source",
                             "map_pose",
                             "--pose-topic",
                             "pose_{id}",
                             "--base-frame",
                             "base_{id}"},
                            dir, "launch");
  ASSERT_EQ(o.code, 0) << o.out << o.err;
  const auto r = parseResult(o.out);
  ASSERT_TRUE(r) << o.out << o.err;
  EXPECT_TRUE(r->success()) << o.out;
  EXPECT_EQ(r->collisions_agent(), 0);
  const std::string wanted =
      "commands on rt/fleet/cmd_1 (geometry_msgs/TwistStamped), pose from rt/fleet/pose_1 "
      "(geometry_msgs/PoseWithCovarianceStamped)";
  EXPECT_NE(slurp(fs::path(logs) / "agent-1.log").find(wanted), std::string::npos);
  EXPECT_NE(slurp(fs::path(logs) / "simhost.log").find(wanted), std::string::npos);
  EXPECT_TRUE(awaitDomainEmpty(kDomain).empty()) << describe(domainProcesses(kDomain));
}

// Without the wall clock there is no robot to speak to: the interface's flags are refused.
TEST(WallClock, RobotInterfaceFlagsNeedTheWallClock) {
  TempDir dir("wall-interface-lockstep");
  const Output o = runToEnd({kCorca, "launch", "--map", map("gap-64-64.map"), "--scen",
                             kSource + "/tests/data/two-robots.scenario", "--agents", "2",
                             "--cmd-type", "twist_stamped", "--domain", "195"},
                            dir, "launch");
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("--cmd-type needs --clock wall"), std::string::npos) << o.err;
}

}  // namespace
}  // namespace corca::it
