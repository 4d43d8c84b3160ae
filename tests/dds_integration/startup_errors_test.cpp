// A fleet that cannot start says why, in one line, and exits: no coordinator, a missing agent,
// an agent hosted twice, an agent the plan does not have, a plan for another map, bad input to
// `corca launch`. No hang: every process here ends by itself within its --wait-s. The roster's
// rules themselves are unit-tested (tests/unit/membership_*_test.cpp); each refusal here asserts
// the same text and exit code once through the real processes.
#include <gtest/gtest.h>

#include "dds_process.h"

namespace corca::it {
namespace {

std::vector<std::string> startupBus(int domain, double waitSeconds) {
  std::ostringstream wait;
  wait << waitSeconds;
  return {"--domain", std::to_string(domain), "--wait-s", wait.str()};
}

const Instance kFour{"gap-64-64.map", "gap/gap-64-64-1.scen", 4, "corca", 200};

Child coordinator(const Instance& i, int domain, double wait, const TempDir& dir,
                  const std::vector<std::string>& extra = {}) {
  return Child(concat(concat(concat({kCoordinator}, i.args()), startupBus(domain, wait)), extra),
               dir / "coordinator.out", dir / "coordinator.err");
}

Child simhost(int domain, double wait, const TempDir& dir, const std::string& tag = "simhost") {
  return Child(concat({kSimHost}, startupBus(domain, wait)), dir / (tag + ".out"),
               dir / (tag + ".err"));
}

Child agent(int id, int domain, double wait, const TempDir& dir, const std::string& tag = "") {
  const std::string name = "agent-" + std::to_string(id) + tag;
  return Child(concat({kAgent, "--id", std::to_string(id)}, startupBus(domain, wait)),
               dir / (name + ".out"), dir / (name + ".err"));
}

void expectOneErrorLine(const std::string& err, const std::string& program) {
  EXPECT_EQ(err.rfind(program + ": error: ", 0) == 0 ||
                err.find("\n" + program + ": error: ") != std::string::npos,
            true)
      << err;
}

TEST(StartupErrors, AgentWithoutCoordinator) {
  constexpr int kDomain = 176;
  DomainGuard guard(kDomain);
  TempDir dir("nocoord-agent");
  Child a = agent(0, kDomain, 2, dir);
  EXPECT_EQ(a.exitCode(), 4);
  const std::string err = a.stderr_text();
  expectOneErrorLine(err, "corca-agent");
  EXPECT_NE(err.find("no coordinator"), std::string::npos) << err;
  EXPECT_NE(err.find("domain 176"), std::string::npos) << err;
}

TEST(StartupErrors, SimHostWithoutCoordinator) {
  constexpr int kDomain = 177;
  DomainGuard guard(kDomain);
  TempDir dir("nocoord-simhost");
  Child s = simhost(kDomain, 2, dir);
  EXPECT_EQ(s.exitCode(), 4);
  const std::string err = s.stderr_text();
  expectOneErrorLine(err, "corca-simhost");
  EXPECT_NE(err.find("no coordinator"), std::string::npos) << err;
  EXPECT_NE(err.find("domain 177"), std::string::npos) << err;
}

TEST(StartupErrors, MissingAgentIsNamed) {
  constexpr int kDomain = 178;
  DomainGuard guard(kDomain);
  TempDir dir("missing-agent");
  Instance three = kFour;
  three.agents = 3;
  Child c = coordinator(three, kDomain, 4, dir);
  Child s = simhost(kDomain, 4, dir);
  Child a0 = agent(0, kDomain, 4, dir);
  Child a2 = agent(2, kDomain, 4, dir);
  EXPECT_EQ(c.exitCode(), 4);
  EXPECT_EQ(s.exitCode(), 4);
  const std::string cErr = c.stderr_text();
  const std::string sErr = s.stderr_text();
  expectOneErrorLine(cErr, "corca-coordinator");
  expectOneErrorLine(sErr, "corca-simhost");
  // "agent 1", not "agents 0-2" nor "agent 1, 2": exactly the one that never came.
  EXPECT_NE(cErr.find("error: agent 1 did not acknowledge"), std::string::npos) << cErr;
  EXPECT_NE(sErr.find("error: agent 1 never reported ready on DDS domain 178"), std::string::npos)
      << sErr;
  // The agents that came end too (no tick ever comes), non-zero, without hanging.
  EXPECT_NE(a0.exitCode(), 0);
  EXPECT_NE(a2.exitCode(), 0);
  EXPECT_TRUE(awaitDomainEmpty(kDomain).empty()) << describe(domainProcesses(kDomain));
}

// Agent 3 never comes, so the roster is still open when the second note for agent 1 is seen.
// The coordinator and the sim host wait long (the refusal ends them, not the wait); the agents
// only as long as they need to get the setup, since no tick ever comes for them.
TEST(StartupErrors, AgentHostedTwice) {
  constexpr int kDomain = 179;
  DomainGuard guard(kDomain);
  TempDir dir("duplicate");
  Child c = coordinator(kFour, kDomain, 20, dir);
  Child s = simhost(kDomain, 20, dir);
  Child first = agent(1, kDomain, 5, dir, "-a");
  Child second = agent(1, kDomain, 5, dir, "-b");
  Child a0 = agent(0, kDomain, 5, dir);
  Child a2 = agent(2, kDomain, 5, dir);
  const int cCode = c.exitCode();
  const int sCode = s.exitCode();
  const std::string cErr = c.stderr_text();
  const std::string sErr = s.stderr_text();
  EXPECT_EQ(cCode, 4) << cErr;
  EXPECT_EQ(sCode, 4) << sErr;
  // The pids are the two copies', in the order their notes were seen.
  const std::string pids = std::to_string(first.pid()) + " and " + std::to_string(second.pid());
  const std::string swapped = std::to_string(second.pid()) + " and " + std::to_string(first.pid());
  const auto refused = [&](const std::string& err) {
    return err.find("error: agent 1 is hosted twice (pids " + pids + ")") != std::string::npos ||
           err.find("error: agent 1 is hosted twice (pids " + swapped + ")") != std::string::npos;
  };
  EXPECT_TRUE(refused(cErr) || refused(sErr)) << "coordinator: " << cErr << "\nsim host: " << sErr;
  // Not the timeout: nobody waited for agent 3 until --wait-s ran out.
  EXPECT_EQ(cErr.find("did not acknowledge"), std::string::npos) << cErr;
  EXPECT_EQ(sErr.find("never reported ready"), std::string::npos) << sErr;
  for (Child* a : {&first, &second, &a0, &a2}) EXPECT_NE(a->exitCode(), 0);
  EXPECT_TRUE(awaitDomainEmpty(kDomain).empty()) << describe(domainProcesses(kDomain));
}

TEST(StartupErrors, AgentNotInThePlan) {
  constexpr int kDomain = 180;
  DomainGuard guard(kDomain);
  TempDir dir("not-in-plan");
  Child c = coordinator(kFour, kDomain, 10, dir);
  Child a = agent(50, kDomain, 10, dir);
  EXPECT_EQ(a.exitCode(), 4);
  const std::string err = a.stderr_text();
  expectOneErrorLine(err, "corca-agent");
  EXPECT_NE(err.find("error: agent 50: not in the plan, which has 4 agents (0-3)"),
            std::string::npos)
      << err;
  // A block that reaches past the plan's end is refused the same way.
  Child block(concat({kAgent, "--ids", "2-5"}, startupBus(kDomain, 10)), dir / "block.out",
              dir / "block.err");
  EXPECT_EQ(block.exitCode(), 4);
  EXPECT_NE(block.stderr_text().find("agents 2-5: not in the plan, which has 4 agents (0-3)"),
            std::string::npos)
      << block.stderr_text();
  c.kill();
}

TEST(StartupErrors, PlanForAnotherMap) {
  constexpr int kDomain = 181;
  DomainGuard guard(kDomain);
  TempDir dir("plan-map");
  const std::string plan = dir / "gap.plan";
  const Output p = runToEnd(concat({kCorca, "plan", "-o", plan}, kFour.args()), dir, "plan");
  ASSERT_EQ(p.code, 0) << p.out << p.err;
  Instance other{"random-64-64-10.map", "random-64-64-10-random-2.scen", 4, "corca", 200};
  Child c = coordinator(other, kDomain, 5, dir, {"--plan", plan});
  EXPECT_EQ(c.exitCode(), 3);
  const std::string err = c.stderr_text();
  expectOneErrorLine(err, "corca-coordinator");
  EXPECT_NE(err.find(plan), std::string::npos) << err;
  EXPECT_NE(err.find("gap-64-64.map"), std::string::npos) << err;
  // The same through `corca launch`: its coordinator refuses the plan, and the launch says so.
  const Output l = runToEnd(concat(launchArgs(other, kDomain), {"--plan", plan}), dir, "launch");
  EXPECT_EQ(l.code, 3) << l.out << l.err;
  EXPECT_NE(l.err.find("gap.plan"), std::string::npos) << l.err;
  EXPECT_TRUE(awaitDomainEmpty(kDomain).empty()) << describe(domainProcesses(kDomain));
}

TEST(StartupErrors, LaunchUnknownFlagIsAUsageError) {
  constexpr int kDomain = 186;
  DomainGuard guard(kDomain);
  TempDir dir("launch-usage");
  const Output o =
      runToEnd(concat(launchArgs(kFour, kDomain), {"--no-such-flag"}), dir, "launch", 20s);
  EXPECT_EQ(o.code, 2) << o.out << o.err;
  EXPECT_NE((o.out + o.err).find("--no-such-flag"), std::string::npos) << o.out << o.err;
  EXPECT_EQ(o.out.find('{'), std::string::npos) << o.out;
  EXPECT_TRUE(domainProcesses(kDomain).empty()) << describe(domainProcesses(kDomain));
}

// A map file that does not exist is a flag error (exit 2, as for `corca run`: CLI11's
// ExistingFile check); one that exists but does not parse is an input error (exit 3). Both are
// refused before any DDS process starts, and name the file.
TEST(StartupErrors, LaunchBadMapIsRefusedBeforeDds) {
  constexpr int kDomain = 187;
  DomainGuard guard(kDomain);
  TempDir dir("launch-input");
  const std::string logs = dir / "logs";
  Instance missing = kFour;
  missing.map = "no-such-map-64-64.map";
  Output o = runToEnd(concat(launchArgs(missing, kDomain), {"--logs", logs}), dir, "missing", 20s);
  EXPECT_EQ(o.code, 2) << o.out << o.err;
  EXPECT_NE((o.out + o.err).find("no-such-map-64-64.map"), std::string::npos) << o.out << o.err;

  const std::string broken = dir / "broken.map";
  std::ofstream(broken) << "type octile\nheight 3\nwidth x\nmap\n...\n";
  std::vector<std::string> args = launchArgs(kFour, kDomain, {"--logs", logs});
  for (std::size_t i = 0; i + 1 < args.size(); ++i)
    if (args[i] == "--map") args[i + 1] = broken;
  o = runToEnd(args, dir, "broken", 20s);
  EXPECT_EQ(o.code, 3) << o.out << o.err;
  EXPECT_NE(o.err.find("broken.map"), std::string::npos) << o.out << o.err;

  EXPECT_TRUE(domainProcesses(kDomain).empty()) << describe(domainProcesses(kDomain));
  // Nothing was started: no process logs.
  EXPECT_FALSE(fs::exists(fs::path(logs) / "coordinator.log"));
  EXPECT_FALSE(fs::exists(fs::path(logs) / "simhost.log"));
}

}  // namespace
}  // namespace corca::it
