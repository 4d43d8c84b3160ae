// Whole fleets under less tidy conditions than one `corca launch`: processes started by hand
// with one agent late, two runs side by side on different domains, many processes claiming
// the same corridors. Every run still equals the in-process engine's.
#include <gtest/gtest.h>

#include "dds_process.h"

namespace corca::it {
namespace {

std::vector<std::string> fleetBus(int domain) {
  return {"--domain", std::to_string(domain), "--wait-s", "30", "--log-level", "info"};
}

// Started by hand, as on real robots: the last agent comes 3 s after the others, well within
// everyone's --wait-s 30. The sim host waits for it; the run is the in-process run.
TEST(Fleet, LateAgentJoinsBeforeTheWaitRunsOut) {
  constexpr int kDomain = 175;
  DomainGuard guard(kDomain);
  TempDir dir("late");
  const Instance instance{"random-64-64-10.map", "random-64-64-10-random-2.scen", 6, "corca", 300};
  const proto::RunResult reference = runInProcess(instance, dir);
  const std::string result = dir / "result.json";
  Child coordinator(concat(concat({kCoordinator}, instance.args()), fleetBus(kDomain)),
                    dir / "coordinator.out", dir / "coordinator.err");
  Child simhost(concat({kSimHost, "--result", result}, fleetBus(kDomain)), dir / "simhost.out",
                dir / "simhost.err");
  std::vector<Child> agents;
  const auto agent = [&](int id) {
    agents.emplace_back(concat({kAgent, "--id", std::to_string(id)}, fleetBus(kDomain)),
                        dir / ("agent-" + std::to_string(id) + ".out"),
                        dir / ("agent-" + std::to_string(id) + ".err"));
  };
  agents.reserve(instance.agents);
  for (int id = 0; id + 1 < instance.agents; ++id) agent(id);
  // The others have the setup and are waiting: nothing can step without the last one.
  EXPECT_TRUE(awaitText(dir.path() / "agent-0.err", "ready for run"))
      << slurp(dir.path() / "agent-0.err");
  std::this_thread::sleep_for(3s);
  EXPECT_FALSE(simhost.poll()) << simhost.stderr_text();
  EXPECT_EQ(slurp(dir.path() / "simhost.err").find("stepping"), std::string::npos);
  agent(instance.agents - 1);

  EXPECT_EQ(simhost.exitCode(), 0) << simhost.stderr_text();
  EXPECT_EQ(coordinator.exitCode(), 0) << coordinator.stderr_text();
  for (Child& a : agents) EXPECT_EQ(a.exitCode(), 0) << a.stderr_text();
  const auto dds = parseResult(slurp(result));
  ASSERT_TRUE(dds) << slurp(result) << simhost.stderr_text();
  expectSameRun(*dds, reference);
  EXPECT_EQ(dds->processes(), instance.agents);
  // What the sim host prints on stdout is the same line as its --result file.
  EXPECT_EQ(parseResult(simhost.stdout_text()).value_or(proto::RunResult{}).steps(), dds->steps());
  EXPECT_TRUE(awaitDomainEmpty(kDomain).empty()) << describe(domainProcesses(kDomain));
}

// Two runs at the same time on domains 182 and 183, on different instances and algorithms:
// any cross-talk would change a result (or be refused as another run's data).
TEST(Fleet, TwoRunsSideBySideOnDifferentDomains) {
  DomainGuard guardA(182);
  DomainGuard guardB(183);
  TempDir dir("side");
  const Instance a{"gap-64-64.map", "gap/gap-64-64-1.scen", 8, "corca", 400};
  const Instance b{"random-64-64-10.map", "random-64-64-10-random-2.scen", 8, "orca", 400};
  const proto::RunResult refA = runInProcess(a, dir);
  const proto::RunResult refB = runInProcess(b, dir);
  ASSERT_NE(refA.flowtime(), refB.flowtime());  // the two are told apart by their results
  Child launchA(launchArgs(a, 182), dir / "a.out", dir / "a.err");
  Child launchB(launchArgs(b, 183), dir / "b.out", dir / "b.err");
  EXPECT_EQ(launchA.exitCode(kLaunchTimeout), 0) << launchA.stderr_text();
  EXPECT_EQ(launchB.exitCode(kLaunchTimeout), 0) << launchB.stderr_text();
  const auto ddsA = parseResult(launchA.stdout_text());
  const auto ddsB = parseResult(launchB.stdout_text());
  ASSERT_TRUE(ddsA) << launchA.stdout_text() << launchA.stderr_text();
  ASSERT_TRUE(ddsB) << launchB.stdout_text() << launchB.stderr_text();
  {
    SCOPED_TRACE("gap, corca, domain 182");
    expectSameRun(*ddsA, refA);
  }
  {
    SCOPED_TRACE("random, orca, domain 183");
    expectSameRun(*ddsB, refB);
  }
  EXPECT_TRUE(awaitDomainEmpty(182).empty()) << describe(domainProcesses(182));
  EXPECT_TRUE(awaitDomainEmpty(183).empty()) << describe(domainProcesses(183));
}

// C-ORCA's corridor tokens claimed across process boundaries: 20 agents through the gap, one
// process per agent and blocks of 5. Never both directions inside one corridor.
class CorridorClaims : public ::testing::TestWithParam<int> {};

TEST_P(CorridorClaims, NoConflictAndSameAsInProcess) {
  const int perProcess = GetParam();
  const int domain = perProcess == 1 ? 184 : 185;
  DomainGuard guard(domain);
  TempDir dir("corridor-" + std::to_string(perProcess));
  const Instance instance{"gap-64-64.map", "gap/gap-64-64-1.scen", 20, "corca", 600};
  const proto::RunResult reference = runInProcess(instance, dir);
  const Output o =
      runToEnd(launchArgs(instance, domain, {"--agents-per-process", std::to_string(perProcess)}),
               dir, "launch");
  ASSERT_EQ(o.code, 0) << o.out << o.err;
  const auto dds = parseResult(o.out);
  ASSERT_TRUE(dds) << o.out << o.err;
  EXPECT_EQ(dds->corridor_conflicts(), 0);
  expectSameRun(*dds, reference);
  EXPECT_EQ(dds->processes(), 20 / perProcess);
  // The prefix is long enough for the run to make progress (an agent arrives).
  EXPECT_GT(reference.arrived(), 0);
  EXPECT_TRUE(awaitDomainEmpty(domain).empty()) << describe(domainProcesses(domain));
}

INSTANTIATE_TEST_SUITE_P(AgentsPerProcess, CorridorClaims, ::testing::Values(1, 5),
                         [](const ::testing::TestParamInfo<int>& info) {
                           return "per_process_" + std::to_string(info.param);
                         });

}  // namespace
}  // namespace corca::it
