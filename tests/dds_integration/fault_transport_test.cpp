// Network faults in wall-clock time (issue 22 item 2; dds/fault_transport.h,
// docs/resilience.md): a wall-clock fleet of one process per robot whose UDP transports delay
// and drop what the other agent processes send. Real processes on real Fast DDS, domains 222
// and 223. Asserted: the run stays safe and solved, and the faults really acted (the agents'
// transport counters, and the ages of the states their decisions used).
#include <gtest/gtest.h>

#include <regex>

#include "dds_process.h"

namespace corca::it {
namespace {

struct Tally {
  long datagrams = 0;
  long lost = 0;
  double delaySumMs = 0.0;  // mean delay times the copies, summed over the processes
  long copies = 0;
  int processes = 0;
};

// The counters every agent logs at the end of the run ("fault transport: ...").
Tally readTallies(const fs::path& logs) {
  const std::regex line(
      R"(fault transport: (\d+) agent-to-agent datagrams received, (\d+) lost \([0-9.]+%\), (\d+) duplicated, mean delay ([0-9.]+) ms)");
  Tally t;
  for (const auto& entry : fs::directory_iterator(logs)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("agent-", 0) != 0 || entry.path().extension() != ".log") continue;
    const std::string text = slurp(entry.path());
    std::smatch m;
    if (!std::regex_search(text, m, line)) continue;
    const long datagrams = std::stol(m[1]);
    const long lost = std::stol(m[2]);
    const long copies = datagrams - lost + std::stol(m[3]);
    t.datagrams += datagrams;
    t.lost += lost;
    t.copies += copies;
    t.delaySumMs += std::stod(m[4]) * static_cast<double>(copies);
    ++t.processes;
  }
  return t;
}

// Six robots crossing the Gap's one-cell opening from both sides, three to a process (one side
// each, so every robot's neighbours across the opening are in the other process), at twice real
// time, with every agent-to-agent datagram 100 ms late and one in ten lost: solved, no
// contact, no corridor entered from both sides; every process counted about 10% of its datagrams
// lost and 100 ms on the rest, and the states its decisions used were a cycle older than the
// fault-free bus delivers them (one cycle: 100 ms).
TEST(FaultTransport, TheGapCrossingUnderLatencyAndLossIsSolvedSafely) {
  constexpr int kDomain = 222;
  DomainGuard guard(kDomain);
  TempDir dir("fault-transport");
  const std::string logs = dir / "logs";
  const Output o = runToEnd({kCorca,
                             "launch",
                             "--json",
                             "--domain",
                             std::to_string(kDomain),
                             "--map",
                             map("gap-64-64.map"),
                             "--scen",
                             kSource + "/tests/data/gap-crossing.scenario",
                             "--agents",
                             "6",
                             "--algo",
                             "corca",
                             "--clock",
                             "wall",
                             "--speed",
                             "2",
                             "--agents-per-process",
                             "3",
                             "--fault",
                             "latency=100ms,loss=10%",
                             "--log-level",
                             "info",
                             "--logs",
                             logs},
                            dir, "launch");
  ASSERT_EQ(o.code, 0) << o.out << o.err;
  const auto r = parseResult(o.out);
  ASSERT_TRUE(r) << o.out << o.err;
  EXPECT_EQ(r->fault(), "latency=0.1s,loss=0.1");
  EXPECT_TRUE(r->success()) << o.out;
  EXPECT_EQ(r->arrived(), 6);
  EXPECT_EQ(r->collisions_agent(), 0);
  EXPECT_EQ(r->collisions_obstacle(), 0);
  EXPECT_EQ(r->corridor_conflicts(), 0);
  EXPECT_EQ(r->processes(), 2);
  ASSERT_TRUE(r->has_realtime());
  EXPECT_EQ(r->realtime().contacts(), 0);
  EXPECT_GT(r->realtime().min_separation(), 0.6);
  // A state 100 ms late misses the next cycle's decision and is used one cycle later.
  EXPECT_GE(r->realtime().state_age_p50_ms(), 150.0) << o.out;

  const Tally t = readTallies(logs);
  EXPECT_EQ(t.processes, 2);
  ASSERT_GT(t.datagrams, 500);
  const double lossRate = static_cast<double>(t.lost) / static_cast<double>(t.datagrams);
  EXPECT_GT(lossRate, 0.07);
  EXPECT_LT(lossRate, 0.13);
  EXPECT_NEAR(t.delaySumMs / static_cast<double>(t.copies), 100.0, 0.5);
  EXPECT_TRUE(awaitDomainEmpty(kDomain).empty()) << describe(domainProcesses(kDomain));
}

// Shared memory bypasses the UDP transport the faults live in: refused, one line naming both
// flags, exit 2, before anything joins DDS.
TEST(FaultTransport, SharedMemoryIsRefusedByName) {
  TempDir dir("fault-shm");
  const Output launch =
      runToEnd({kCorca, "launch", "--map", map("gap-64-64.map"), "--scen",
                kSource + "/tests/data/gap-crossing.scenario", "--agents", "6", "--clock", "wall",
                "--fault", "latency=100ms", "--transport", "shm", "--domain", "223"},
               dir, "launch");
  EXPECT_EQ(launch.code, 2);
  EXPECT_NE(launch.err.find("--fault with --clock wall acts inside the UDP transport: not with "
                            "--transport shm"),
            std::string::npos)
      << launch.err;
  const Output agent = runToEnd({kAgent, "--id", "0", "--clock", "wall", "--fault", "loss=10%",
                                 "--transport", "shm", "--domain", "223"},
                                dir, "agent");
  EXPECT_EQ(agent.code, 2);
  EXPECT_NE(agent.err.find("--transport shm"), std::string::npos) << agent.err;
  EXPECT_NE(agent.err.find("--fault"), std::string::npos) << agent.err;
  EXPECT_TRUE(domainProcesses(223).empty());
}

}  // namespace
}  // namespace corca::it
