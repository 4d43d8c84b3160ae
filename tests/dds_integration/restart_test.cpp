// A robot's agent process restarts mid-run: it comes back from its setup cache, without the
// coordinator (long gone by then), is taken back by the sim host, and its agent goes on from
// where the fleet last saw it, whether the sim host had noticed the loss or not. A second process
// for agents that are still hosted is refused, and a bad cache file is named.
#include <gtest/gtest.h>

#include "dds_process.h"

namespace corca::it {
namespace {

// Long enough to restart in the middle: 994 steps, at ten times real time about 10 s. On an
// open map, so that the restart's pause does not turn into a jam the algorithm cannot clear
// (a gap-map instance did: a legitimate C-ORCA* failure, not what this test is about).
const Instance kInstance{"random-64-64-10.map", "random-64-64-10-random-1.scen", 6, "corca", 0};
constexpr int kRestarted = 3;

std::vector<std::string> restartBus(int domain, double waitSeconds = 30) {
  return {"--domain", std::to_string(domain), "--wait-s", std::to_string(waitSeconds), "--lease-s",
          "1",        "--log-level",          "info"};
}

class Fleet {
 public:
  Fleet(int domain, const TempDir& dir, const std::vector<std::string>& simHostFlags)
      : domain_(domain), dir_(dir) {
    coordinator_ = Child(concat(concat({kCoordinator}, kInstance.args()), restartBus(domain)),
                         dir / "coordinator.out", dir / "coordinator.err");
    simhost_ = Child(
        concat(concat({kSimHost, "--realtime", "--speed", "10", "--result", dir / "result.json"},
                      simHostFlags),
               restartBus(domain)),
        dir / "simhost.out", dir / "simhost.err");
    agents_.resize(kInstance.agents);
    for (int id = 0; id < kInstance.agents; ++id) startAgent(id, "agent-" + std::to_string(id));
  }

  void startAgent(int id, const std::string& tag, double waitSeconds = 30) {
    agents_[static_cast<std::size_t>(id)] =
        Child(concat({kAgent, "--id", std::to_string(id), "--setup-cache", cache(id)},
                     restartBus(domain_, waitSeconds)),
              dir_ / (tag + ".out"), dir_ / (tag + ".err"));
  }

  std::string cache(int id) const { return dir_ / ("agent-" + std::to_string(id) + ".setup"); }
  Child& agent(int id) { return agents_[static_cast<std::size_t>(id)]; }
  Child& simhost() { return simhost_; }
  Child& coordinator() { return coordinator_; }

  // Waits until the coordinator has left (every agent acknowledged) and the run is stepping.
  bool awaitStepping() {
    const bool left = coordinator_.exitCode() == 0;
    EXPECT_TRUE(left) << coordinator_.stderr_text();
    const bool stepping = awaitText(dir_.path() / "simhost.err", "; stepping");
    EXPECT_TRUE(stepping) << slurp(dir_.path() / "simhost.err");
    return left && stepping;
  }

  std::optional<proto::RunResult> result() {
    EXPECT_EQ(simhost_.exitCode(kLaunchTimeout), 0) << simhost_.stderr_text();
    for (Child& a : agents_) EXPECT_EQ(a.exitCode(), 0) << a.stderr_text();
    return parseResult(slurp(dir_.path() / "result.json"));
  }

 private:
  int domain_;
  const TempDir& dir_;
  Child coordinator_;
  Child simhost_;
  std::vector<Child> agents_;
};

void expectRejoinedAndSolved(const std::optional<proto::RunResult>& result, Fleet& fleet) {
  ASSERT_TRUE(result) << fleet.simhost().stderr_text();
  EXPECT_TRUE(result->success()) << result->stop_reason() << " " << result->stop_detail();
  EXPECT_EQ(result->stop_reason(), "solved");
  ASSERT_EQ(result->rejoined_agents_size(), 1);
  EXPECT_EQ(result->rejoined_agents(0), kRestarted);
  EXPECT_EQ(result->lost_agents_size(), 0);
  EXPECT_EQ(result->corridor_conflicts(), 0);
  EXPECT_EQ(result->collisions_agent(), 0);
  EXPECT_EQ(result->collisions_obstacle(), 0);
}

TEST(Restart, AgentRejoinsFromItsCacheBeforeTheSimHostNoticesTheLoss) {
  constexpr int kDomain = 188;
  DomainGuard guard(kDomain);
  TempDir dir("restart");
  Fleet fleet(kDomain, dir, {});
  ASSERT_TRUE(fleet.awaitStepping());
  std::this_thread::sleep_for(1500ms);
  ASSERT_TRUE(fs::exists(fleet.cache(kRestarted)));
  fleet.agent(kRestarted).kill();
  // At once: back well within the lease, so the run never counts the agent as lost.
  fleet.startAgent(kRestarted, "restarted");
  const auto result = fleet.result();
  expectRejoinedAndSolved(result, fleet);
  const std::string log = fleet.agent(kRestarted).stderr_text();
  EXPECT_NE(log.find("from " + fleet.cache(kRestarted)), std::string::npos) << log;
  EXPECT_NE(log.find("rejoined the run at step"), std::string::npos) << log;
  EXPECT_TRUE(awaitDomainEmpty(kDomain).empty()) << describe(domainProcesses(kDomain));
}

TEST(Restart, LostAgentComesBackWhenLossIsTolerated) {
  constexpr int kDomain = 189;
  DomainGuard guard(kDomain);
  TempDir dir("lost-back");
  Fleet fleet(kDomain, dir, {"--tolerate-loss"});
  ASSERT_TRUE(fleet.awaitStepping());
  std::this_thread::sleep_for(1000ms);
  fleet.agent(kRestarted).kill();
  // The sim host gives the agent up (it stands as an obstacle), then takes it back.
  EXPECT_TRUE(awaitText(dir.path() / "simhost.err", "lost agent 3"))
      << slurp(dir.path() / "simhost.err");
  fleet.startAgent(kRestarted, "restarted");
  const auto result = fleet.result();
  expectRejoinedAndSolved(result, fleet);
  EXPECT_NE(slurp(dir.path() / "simhost.err").find("agent 3 back"), std::string::npos)
      << slurp(dir.path() / "simhost.err");
  EXPECT_TRUE(awaitDomainEmpty(kDomain).empty()) << describe(domainProcesses(kDomain));
}

TEST(Restart, SecondProcessForHostedAgentsIsRefused) {
  constexpr int kDomain = 190;
  DomainGuard guard(kDomain);
  TempDir dir("duplicate");
  Fleet fleet(kDomain, dir, {});
  ASSERT_TRUE(fleet.awaitStepping());
  Child duplicate(
      concat({kAgent, "--id", std::to_string(kRestarted), "--setup-cache", fleet.cache(kRestarted)},
             restartBus(kDomain, 3)),
      dir / "duplicate.out", dir / "duplicate.err");
  EXPECT_EQ(duplicate.exitCode(), 4) << duplicate.stderr_text();
  EXPECT_NE(duplicate.stderr_text().find(
                "error: agent 3: the run is under way and the sim host has not taken agent 3 back "
                "(another process still hosts them: a duplicate, or one whose lease has not run "
                "out yet)"),
            std::string::npos)
      << duplicate.stderr_text();
  // The run itself is undisturbed.
  const auto result = fleet.result();
  ASSERT_TRUE(result);
  EXPECT_TRUE(result->success()) << result->stop_reason() << " " << result->stop_detail();
  EXPECT_EQ(result->rejoined_agents_size(), 0);
  EXPECT_TRUE(awaitDomainEmpty(kDomain).empty()) << describe(domainProcesses(kDomain));
}

TEST(Restart, UnreadableSetupCacheIsNamed) {
  constexpr int kDomain = 191;
  DomainGuard guard(kDomain);
  TempDir dir("bad-cache");
  const std::string cache = dir / "agent-0.setup";
  std::ofstream(cache) << "not a setup\n";
  const Output o =
      runToEnd(concat({kAgent, "--id", "0", "--setup-cache", cache}, restartBus(kDomain, 3)), dir,
               "agent", 30s);
  EXPECT_EQ(o.code, 3) << o.err;
  EXPECT_NE(o.err.find(cache + ": not a corca setup cache"), std::string::npos) << o.err;
}

}  // namespace
}  // namespace corca::it
