// A run that loses a process: SIGKILL of one agent process mid-run ends the run with
// agent_lost (or, with --tolerate-loss, lets it go on), and Ctrl-C of `corca launch` stops
// every process. Nothing of the run's domain is left afterwards.
#include <gtest/gtest.h>

#include <cmath>

#include "dds_process.h"

namespace corca::it {
namespace {

constexpr double kDt = 0.1;  // default step, s: --realtime paces steps at this

const Instance kSmall{"gap-64-64.map", "gap/gap-64-64-1.scen", 6, "corca", 0};

// The single process hosting `--id <id>` on the domain, waiting for it to appear.
pid_t findAgent(int domain, int id, Child& launch) {
  const auto deadline = Clock::now() + kProcessTimeout;
  while (Clock::now() < deadline && !launch.poll()) {
    const auto pids = domainProcesses(domain, "--id", std::to_string(id));
    if (pids.size() == 1) return pids[0];
    std::this_thread::sleep_for(20ms);
  }
  ADD_FAILURE() << "no single corca-agent --id " << id << " on domain " << domain
                << (launch.poll() ? " (the launch had already ended)" : "") << ":\n"
                << describe(domainProcesses(domain));
  return -1;
}

struct KilledRun {
  Output launch;
  std::optional<proto::RunResult> result;
  double killStepBound = 0;  // the sim host had published at most this many steps at the kill
};

// Launches in real time, waits for the sim host to step, SIGKILLs agent 3.
KilledRun killAgentThree(int domain, int maxSteps, bool tolerate, const TempDir& dir) {
  Instance instance = kSmall;
  instance.maxSteps = maxSteps;
  std::vector<std::string> extra = {"--realtime", "--lease-s", "1",         "--log-level",
                                    "info",       "--logs",    dir / "logs"};
  if (tolerate) extra.push_back("--tolerate-loss");
  Child launch(launchArgs(instance, domain, extra), dir / "launch.out", dir / "launch.err");
  KilledRun run;
  const bool stepping = awaitText(dir.path() / "logs" / "simhost.log", "; stepping");
  EXPECT_TRUE(stepping) << slurp(dir.path() / "logs" / "simhost.log");
  const auto seen = Clock::now();
  std::this_thread::sleep_for(1500ms);
  const pid_t agent = findAgent(domain, 3, launch);
  if (stepping && agent > 0) {
    EXPECT_EQ(::kill(agent, SIGKILL), 0);
    // Steps are paced at kDt from the moment the sim host logged "stepping" (before we saw it):
    // a generous bound on the steps done by now.
    run.killStepBound =
        std::ceil(std::chrono::duration<double>(Clock::now() - seen).count() / kDt) + 10;
  }
  run.launch.code = launch.exitCode(kLaunchTimeout);
  run.launch.out = launch.stdout_text();
  run.launch.err = launch.stderr_text();
  run.result = parseResult(run.launch.out);
  return run;
}

TEST(Loss, KilledAgentEndsTheRunAsAgentLost) {
  constexpr int kDomain = 170;
  DomainGuard guard(kDomain);
  TempDir dir("killed");
  const KilledRun run = killAgentThree(kDomain, 600, false, dir);
  EXPECT_EQ(run.launch.code, 4) << run.launch.out << run.launch.err;
  ASSERT_TRUE(run.result) << run.launch.out << run.launch.err;
  EXPECT_EQ(run.result->stop_reason(), "agent_lost");
  EXPECT_FALSE(run.result->success());
  EXPECT_EQ(run.result->stop_detail(), "agent 3 vanished (DDS lease expired)");
  ASSERT_EQ(run.result->lost_agents_size(), 1);
  EXPECT_EQ(run.result->lost_agents(0), 3);
  EXPECT_LT(run.result->steps(), 600);  // ended by the loss, not by the step limit
  EXPECT_EQ(run.result->processes(), 6);
  // `corca launch` names what went wrong on stderr.
  EXPECT_NE(run.launch.err.find("corca: error:"), std::string::npos) << run.launch.err;
  EXPECT_TRUE(awaitDomainEmpty(kDomain).empty()) << describe(domainProcesses(kDomain));
}

TEST(Loss, ToleratedLossKeepsTheRunGoing) {
  constexpr int kDomain = 171;
  DomainGuard guard(kDomain);
  TempDir dir("tolerated");
  constexpr int kMaxSteps = 100;
  const KilledRun run = killAgentThree(kDomain, kMaxSteps, true, dir);
  EXPECT_EQ(run.launch.code, 0) << run.launch.out << run.launch.err;
  ASSERT_TRUE(run.result) << run.launch.out << run.launch.err;
  ASSERT_EQ(run.result->lost_agents_size(), 1) << run.launch.out;
  EXPECT_EQ(run.result->lost_agents(0), 3);
  // The loss was seen during the run (lost_agents), and the run went on past it to its end.
  EXPECT_GT(run.result->steps(), run.killStepBound) << run.launch.out;
  EXPECT_TRUE(run.result->stop_reason() == "max_steps" ||
              run.result->stop_reason() == "arrived_except_lost")
      << run.result->stop_reason();
  if (run.result->stop_reason() == "max_steps") {
    EXPECT_EQ(run.result->steps(), kMaxSteps);
  }
  EXPECT_EQ(run.result->corridor_conflicts(), 0);
  EXPECT_TRUE(awaitDomainEmpty(kDomain).empty()) << describe(domainProcesses(kDomain));
}

TEST(Loss, CtrlCStopsEveryProcess) {
  constexpr int kDomain = 172;
  DomainGuard guard(kDomain);
  TempDir dir("ctrlc");
  Instance instance = kSmall;
  instance.maxSteps = 600;  // a minute of real time: it is still running when interrupted
  Child launch(launchArgs(instance, kDomain,
                          {"--realtime", "--log-level", "info", "--logs", dir / "logs", "--record",
                           dir / "run.rec"}),
               dir / "launch.out", dir / "launch.err");
  EXPECT_TRUE(awaitText(dir.path() / "logs" / "simhost.log", "; stepping"));
  std::this_thread::sleep_for(1s);
  EXPECT_EQ(domainProcesses(kDomain, "--id", "0").size(), 1u) << describe(domainProcesses(kDomain));
  launch.signal(SIGINT);
  // Stopping takes at most the launch's grace (3 s) and its kill: well within 20 s.
  EXPECT_EQ(launch.exitCode(20s), 130) << launch.stderr_text();
  EXPECT_NE(launch.stderr_text().find("interrupted"), std::string::npos) << launch.stderr_text();
  EXPECT_TRUE(awaitDomainEmpty(kDomain, 2s).empty()) << describe(domainProcesses(kDomain));
  // The user still gets the run's result, naming why and where it stopped, and its record.
  const auto result = parseResult(launch.stdout_text());
  ASSERT_TRUE(result.has_value()) << launch.stdout_text() << launch.stderr_text();
  EXPECT_EQ(result->stop_reason(), "interrupted");
  EXPECT_FALSE(result->success());
  EXPECT_GT(result->steps(), 0);
  EXPECT_LT(result->steps(), instance.maxSteps);
  const Output inspect = runToEnd({kCorca, "inspect", dir / "run.rec"}, dir, "inspect");
  EXPECT_EQ(inspect.code, 0) << inspect.err;
}

// A sim host killed outright writes no result, but its record reads up to the last frame it
// wrote, and the launch names what died.
TEST(Loss, AKilledSimHostLeavesItsRecordReadable) {
  constexpr int kDomain = 174;
  DomainGuard guard(kDomain);
  TempDir dir("simhost-kill");
  Instance instance = kSmall;
  instance.maxSteps = 600;
  Child launch(launchArgs(instance, kDomain,
                          {"--realtime", "--log-level", "info", "--logs", dir / "logs", "--record",
                           dir / "run.rec"}),
               dir / "launch.out", dir / "launch.err");
  EXPECT_TRUE(awaitText(dir.path() / "logs" / "simhost.log", "; stepping"));
  std::this_thread::sleep_for(1s);
  std::vector<pid_t> simhost;
  for (const pid_t pid : domainProcesses(kDomain))
    if (!cmdline(pid).empty() && cmdline(pid)[0].ends_with("corca-simhost")) simhost.push_back(pid);
  ASSERT_EQ(simhost.size(), 1u) << describe(domainProcesses(kDomain));
  EXPECT_EQ(::kill(simhost[0], SIGKILL), 0);
  EXPECT_EQ(launch.exitCode(20s), 4) << launch.stderr_text();
  EXPECT_NE(launch.stderr_text().find("corca-simhost died of signal 9"), std::string::npos)
      << launch.stderr_text();
  EXPECT_TRUE(awaitDomainEmpty(kDomain, 2s).empty()) << describe(domainProcesses(kDomain));
  // The last frame it shows is one the sim host stepped to before the kill.
  const Output inspect = runToEnd({kCorca, "inspect", dir / "run.rec"}, dir, "inspect");
  EXPECT_EQ(inspect.code, 0) << inspect.err;
  EXPECT_NE(inspect.out.find("corca step "), std::string::npos) << inspect.out;
  EXPECT_EQ(inspect.out.find("corca step 0\n"), std::string::npos) << inspect.out;
}

}  // namespace
}  // namespace corca::it
