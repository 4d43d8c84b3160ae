// DDS-Security over real processes (issue 24 item 5, docs/security.md): a fleet with
// `--security` runs exactly as one without; a participant whose certificate another CA signed,
// or that has none, never sees the fleet's data; a process holding agent block 0-1's certificate
// can neither host block 2-3, nor publish a tick, nor pose as block 2-3, and the run goes on
// undisturbed. Domains 218-221.
#include <gtest/gtest.h>

#include "dds_process.h"

namespace corca::it {
namespace {

const std::string kRogue = CORCA_ROGUE_BIN;
const Instance kSecured{"random-64-64-10.map", "random-64-64-10-random-1.scen", 4, "corca", 0};

// `corca keys DIR` for kSecured's fleet in processes of two agents.
void makeKeys(const TempDir& dir, const std::string& name) {
  const Output o =
      runToEnd({kCorca, "keys", dir / name, "--agents", "4", "--agents-per-process", "2"}, dir,
               "keys-" + name, 60s);
  ASSERT_EQ(o.code, 0) << o.err;
}

// A generous wait: on a loaded machine a PKI-DH handshake that lost a message waits for Fast DDS
// to resend it (docs/security.md, "What is protected, and what is not"); a test must not flake
// on that.
std::vector<std::string> securedLaunch(int domain, const TempDir& dir, const std::string& keys,
                                       const std::string& logs) {
  return launchArgs(kSecured, domain,
                    {"--agents-per-process", "2", "--wait-s", "60", "--security", dir / keys,
                     "--logs", dir / logs});
}

proto::RunResult resultOf(Child& launch) {
  EXPECT_EQ(launch.exitCode(kLaunchTimeout), 0) << launch.stderr_text();
  const auto r = parseResult(launch.stdout_text());
  EXPECT_TRUE(r) << launch.stdout_text() << launch.stderr_text();
  return r.value_or(proto::RunResult{});
}

void expectSameDdsRun(const proto::RunResult& secured, const proto::RunResult& plain) {
  EXPECT_EQ(secured.stop_reason(), "solved");
  EXPECT_EQ(secured.steps(), plain.steps());
  EXPECT_EQ(secured.stop_reason(), plain.stop_reason());
  EXPECT_EQ(secured.flowtime(), plain.flowtime());  // exact: same arithmetic
  EXPECT_EQ(secured.makespan(), plain.makespan());
  EXPECT_EQ(arrivalsText(secured), arrivalsText(plain));
  EXPECT_EQ(secured.collisions_agent(), plain.collisions_agent());
  EXPECT_EQ(secured.collisions_obstacle(), plain.collisions_obstacle());
}

TEST(Security, SecuredFleetRunsAsUnsecured) {
  DomainGuard guardA(218);
  DomainGuard guardB(219);
  TempDir dir("security-same");
  makeKeys(dir, "keys");
  Child secured(securedLaunch(218, dir, "keys", "logs"), dir / "secured.out", dir / "secured.err");
  Child plain(launchArgs(kSecured, 219, {"--agents-per-process", "2", "--wait-s", "20"}),
              dir / "plain.out", dir / "plain.err");
  const proto::RunResult a = resultOf(secured);
  const proto::RunResult b = resultOf(plain);
  expectSameDdsRun(a, b);
  EXPECT_GT(a.steps(), 0);
}

TEST(Security, ForeignOrMissingCertificateSeesNothing) {
  constexpr int kDomain = 220;
  DomainGuard guard(kDomain);
  TempDir dir("security-foreign");
  makeKeys(dir, "keys");
  makeKeys(dir, "other");  // a second CA: its certificates are as good, but not this fleet's
  Child launch(securedLaunch(kDomain, dir, "keys", "logs"), dir / "launch.out", dir / "launch.err");
  // Both pose as block 0-1 at start-up: on an unsecured fleet, that aborts the run (hosted twice).
  const std::vector<std::string> bus = {"--domain", std::to_string(kDomain), "--wait-s", "3"};
  Child foreign(concat({kAgent, "--ids", "0-1", "--security", dir / "other/agent-0-1"}, bus),
                dir / "foreign.out", dir / "foreign.err");
  Child bare(concat({kAgent, "--ids", "0-1"}, bus), dir / "bare.out", dir / "bare.err");
  for (Child* rogue : {&foreign, &bare}) {
    EXPECT_EQ(rogue->exitCode(), 4) << rogue->stderr_text();
    EXPECT_NE(rogue->stderr_text().find("no coordinator published a setup"), std::string::npos)
        << rogue->stderr_text();
  }
  const proto::RunResult r = resultOf(launch);
  EXPECT_EQ(r.stop_reason(), "solved");
}

TEST(Security, StolenAgentCertificateIsRefused) {
  constexpr int kDomain = 221;
  DomainGuard guard(kDomain);
  TempDir dir("security-stolen");
  makeKeys(dir, "keys");
  const std::string stolen = dir / "keys/agent-0-1";
  // Posing as block 2-3 from 0-1's own partition, which its grant allows: the readers see that
  // the sender's GUID is not 2-3's certificate's. The note is out before the fleet starts
  // (transient-local: every reader gets it); unchecked, it aborts the start ("agents 2-3 belongs
  // to run rogue").
  Child claim({kRogue, "--claim", "2-3", "--seconds", "8", "--security", stolen, "--domain",
               std::to_string(kDomain)},
              dir / "claim.out", dir / "claim.err");
  ASSERT_TRUE(awaitText(dir / "claim.out", "sent the ready note", 30s)) << claim.stderr_text();
  Child launch(securedLaunch(kDomain, dir, "keys", "logs"), dir / "launch.out", dir / "launch.err");
  // Hosting block 2-3 with 0-1's certificate: its grant has no partition for 2-3.
  Child host(concat({kAgent, "--ids", "2-3", "--security", stolen},
                    {"--domain", std::to_string(kDomain), "--wait-s", "3"}),
             dir / "host.out", dir / "host.err");
  // A tick: the sim host's topic, in no agent's grant.
  Child tick({kRogue, "--tick", "--security", stolen, "--domain", std::to_string(kDomain)},
             dir / "tick.out", dir / "tick.err");
  EXPECT_EQ(host.exitCode(), 4) << host.stderr_text();
  EXPECT_NE(host.stderr_text().find("not granted to this process"), std::string::npos)
      << host.stderr_text();
  EXPECT_EQ(tick.exitCode(), 5) << tick.stdout_text() << tick.stderr_text();
  EXPECT_NE(tick.stdout_text().find("refused: cannot create writer for corca/tick"),
            std::string::npos)
      << tick.stdout_text();
  const proto::RunResult r = resultOf(launch);
  EXPECT_EQ(r.stop_reason(), "solved");
  // The coordinator or the sim host (whichever matched the rogue first; on a loaded machine the
  // coordinator may be gone by then) refused the forged note.
  const std::string logs = slurp(dir / "logs/coordinator.log") + slurp(dir / "logs/simhost.log");
  EXPECT_NE(logs.find("agent-2-3 from a participant without its certificate"), std::string::npos)
      << logs;
  claim.kill();  // done: its note was seen and refused
}

TEST(Security, MissingFileIsNamedBeforeJoining) {
  TempDir dir("security-files");
  makeKeys(dir, "keys");
  fs::remove(dir / "keys/agent-2-3/permissions.p7s");
  const Output agent =
      runToEnd({kAgent, "--ids", "2-3", "--domain", "218", "--security", dir / "keys/agent-2-3"},
               dir, "agent", 30s);
  EXPECT_EQ(agent.code, 2) << agent.err;
  EXPECT_NE(agent.err.find(dir / "keys/agent-2-3/permissions.p7s"), std::string::npos) << agent.err;
  const Output launch = runToEnd(securedLaunch(218, dir, "keys", "logs"), dir, "launch", 30s);
  EXPECT_EQ(launch.code, 2) << launch.err;
  EXPECT_NE(launch.err.find("agent-2-3/permissions.p7s"), std::string::npos) << launch.err;
  // corca keys never writes over a fleet's keys unless told to.
  const Output again = runToEnd({kCorca, "keys", dir / "keys", "--agents", "4"}, dir, "again");
  EXPECT_EQ(again.code, 2) << again.err;
  EXPECT_NE(again.err.find("not empty"), std::string::npos) << again.err;
}

}  // namespace
}  // namespace corca::it
