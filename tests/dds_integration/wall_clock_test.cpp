// Wall-clock fleets (issue 21, docs/realtime.md): every agent process runs its own loop on the
// steady clock against the real-time world (corca-simhost --clock wall). Real processes on real
// Fast DDS; the assertions are about what happened to the bodies, never about timing.
#include <gtest/gtest.h>

#include <algorithm>
#include <csignal>
#include <thread>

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

// A wall-clock fleet of three processes loses the one hosting agents 2-3 (SIGKILL once the
// robots move): the world gives it up a lease and a half later, and the run either ends there
// (agent_lost, naming them) or, with --tolerate-loss, goes on with their robots as static
// obstacles where they stopped, without a contact.
struct WallKill {
  Output launch;
  std::optional<proto::RunResult> result;
  std::string agentLog;
};

WallKill killAgentsTwoAndThree(int domain, bool tolerate, const TempDir& dir) {
  std::vector<std::string> argv = crossingArgs(domain, "corca");
  const std::string logs = dir / "logs";
  argv.back() = "2";  // agents per process: three processes
  // At twice real time rather than five: a contact here must come from the loss, never from a
  // loaded machine's late loops. 400 steps bound the run that goes on.
  *std::find(argv.begin(), argv.end(), "5") = "2";
  argv.insert(argv.end(),
              {"--lease-s", "1", "--log-level", "info", "--logs", logs, "--max-steps", "400"});
  if (tolerate) argv.push_back("--tolerate-loss");
  Child launch(argv, dir / "launch.out", dir / "launch.err");
  EXPECT_TRUE(awaitText(fs::path(logs) / "simhost.log", "; wall clock"));
  std::this_thread::sleep_for(1500ms);
  const auto pids = domainProcesses(domain, "--ids", "2-3");
  EXPECT_EQ(pids.size(), 1U) << describe(domainProcesses(domain));
  if (pids.size() == 1) {
    EXPECT_EQ(::kill(pids[0], SIGKILL), 0);
  }
  WallKill run;
  run.launch.code = launch.exitCode(kLaunchTimeout);
  run.launch.out = launch.stdout_text();
  run.launch.err = launch.stderr_text();
  run.result = parseResult(run.launch.out);
  run.agentLog = slurp(fs::path(logs) / "agent-0-1.log");
  return run;
}

TEST(WallClock, AKilledProcessEndsTheRunAsAgentLost) {
  constexpr int kDomain = 227;
  DomainGuard guard(kDomain);
  TempDir dir("wall-killed");
  const WallKill run = killAgentsTwoAndThree(kDomain, false, dir);
  EXPECT_EQ(run.launch.code, 4) << run.launch.out << run.launch.err;
  ASSERT_TRUE(run.result) << run.launch.out << run.launch.err;
  EXPECT_EQ(run.result->stop_reason(), "agent_lost");
  EXPECT_EQ(run.result->stop_detail(), "agents 2-3 vanished (DDS lease expired)");
  ASSERT_EQ(run.result->lost_agents_size(), 2);
  EXPECT_EQ(run.result->lost_agents(0), 2);
  EXPECT_EQ(run.result->collisions_agent(), 0);
  EXPECT_TRUE(awaitDomainEmpty(kDomain).empty()) << describe(domainProcesses(kDomain));
}

TEST(WallClock, WithToleratedLossesTheOthersGoOnAroundTheStoppedRobots) {
  constexpr int kDomain = 228;
  DomainGuard guard(kDomain);
  TempDir dir("wall-tolerated");
  const WallKill run = killAgentsTwoAndThree(kDomain, true, dir);
  EXPECT_EQ(run.launch.code, 0) << run.launch.out << run.launch.err;
  ASSERT_TRUE(run.result) << run.launch.out << run.launch.err;
  // Whether the others get home depends on where the lost robots stopped (the Gap's opening is
  // one cell wide); they are never run into, and the run goes on to its end.
  EXPECT_NE(run.result->stop_reason(), "agent_lost");
  ASSERT_EQ(run.result->lost_agents_size(), 2);
  EXPECT_EQ(run.result->lost_agents(1), 3);
  EXPECT_EQ(run.result->collisions_agent(), 0);
  EXPECT_EQ(run.result->realtime().contacts(), 0);
  EXPECT_NE(run.agentLog.find("agent 3 lost: a static obstacle from now on"), std::string::npos)
      << run.agentLog;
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
