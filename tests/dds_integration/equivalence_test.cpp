// `corca launch` (coordinator, sim host and agent processes over real Fast DDS) gives exactly
// the run of `corca run` (the in-process engine): lock-step determinism, for every algorithm.
#include <gtest/gtest.h>

#include <tuple>

#include "dds_process.h"

namespace corca::it {
namespace {

// Adding an algorithm is one line here; those `corca launch` refuses (exit 2) are skipped.
const std::vector<std::string> kAlgos = {"orca",          "corca",     "lns-orca",
                                         "corca-nodrift", "orca-mapf", "corca-mapf"};

const std::vector<Instance> kInstances = {
    {"gap-64-64.map", "gap/gap-64-64-1.scen", 12, "", 600},
    {"random-64-64-10.map", "random-64-64-10-random-2.scen", 10, "", 400},
};

// Domains 150-165: 150 + 2 * algo + instance (up to 8 algorithms).
constexpr int kFirstDomain = 150;

class Equivalence : public ::testing::TestWithParam<std::tuple<std::size_t, std::size_t>> {};

void checkLaunch(const Instance& instance, int domain, int agentsPerProcess,
                 const std::string& tag) {
  DomainGuard guard(domain);
  TempDir dir(tag);
  if (!algoAvailable(instance.algo, dir)) GTEST_SKIP() << instance.algo << " is not built in";
  const proto::RunResult reference = runInProcess(instance, dir);
  const Output o = runToEnd(
      launchArgs(instance, domain, {"--agents-per-process", std::to_string(agentsPerProcess)}), dir,
      "launch");
  ASSERT_EQ(o.code, 0) << o.out << o.err;
  const auto dds = parseResult(o.out);
  ASSERT_TRUE(dds) << o.out << o.err;
  expectSameRun(*dds, reference);
  EXPECT_EQ(dds->processes(), (instance.agents + agentsPerProcess - 1) / agentsPerProcess);
  EXPECT_EQ(dds->stop_detail(), "");
  EXPECT_TRUE(awaitDomainEmpty(domain).empty()) << describe(domainProcesses(domain));
}

TEST_P(Equivalence, LaunchEqualsInProcess) {
  const auto [algo, inst] = GetParam();
  Instance instance = kInstances[inst];
  instance.algo = kAlgos[algo];
  checkLaunch(instance, kFirstDomain + 2 * static_cast<int>(algo) + static_cast<int>(inst), 1,
              "eq-" + instance.algo);
}

// Every algorithm on the Gap (corridors, tokens and the fallback's groups cross processes there);
// the random map, without corridors, for one algorithm of each family.
INSTANTIATE_TEST_SUITE_P(AlgosAndInstances, Equivalence,
                         ::testing::Values(std::tuple<std::size_t, std::size_t>{0, 0},
                                           std::tuple<std::size_t, std::size_t>{1, 0},
                                           std::tuple<std::size_t, std::size_t>{2, 0},
                                           std::tuple<std::size_t, std::size_t>{3, 0},
                                           std::tuple<std::size_t, std::size_t>{4, 0},
                                           std::tuple<std::size_t, std::size_t>{5, 0},
                                           std::tuple<std::size_t, std::size_t>{0, 1},
                                           std::tuple<std::size_t, std::size_t>{1, 1}),
                         [](const ::testing::TestParamInfo<Equivalence::ParamType>& info) {
                           std::string name = kAlgos[std::get<0>(info.param)] + "_" +
                                              (std::get<1>(info.param) == 0 ? "gap" : "random");
                           for (char& c : name)
                             if (c == '-') c = '_';
                           return name;
                         });

// Blocks of agents per process take part in the same lock-step run.
TEST(EquivalenceBlocks, CorcaGapFourAgentsPerProcess) {
  Instance instance = kInstances[0];
  instance.algo = "corca";
  checkLaunch(instance, 166, 4, "eq-block");
}

// Under network faults in steps (issue 22, docs/resilience.md) the DDS agents apply the same
// fates on receive as the in-process bus: every family at 200 ms and 10% loss, and one run under
// every kind of fault at once, blocks of agents per process included. Domains 210-216.
const std::string kFaults = "latency=200ms,loss=10%";
const std::string kEveryFault =
    "seed=4,latency=100ms,jitter=100ms,loss=5%,burst=2%/30%,dup=5%,reorder=10%/200ms,"
    "partition=20s-30s/0-5";

void checkFaultyLaunch(const Instance& instance, const std::string& spec, int domain,
                       int agentsPerProcess, const std::string& tag) {
  DomainGuard guard(domain);
  TempDir dir(tag);
  if (!algoAvailable(instance.algo, dir)) GTEST_SKIP() << instance.algo << " is not built in";
  const std::vector<std::string> fault = {"--fault", spec};
  const Output local =
      runToEnd(concat(concat({kCorca, "run", "--json"}, instance.args()), fault), dir, "inprocess");
  ASSERT_EQ(local.code, 0) << local.err;
  const auto reference = parseResult(local.out);
  ASSERT_TRUE(reference) << local.out << local.err;
  const Output o = runToEnd(
      launchArgs(instance, domain,
                 concat({"--agents-per-process", std::to_string(agentsPerProcess)}, fault)),
      dir, "launch");
  ASSERT_EQ(o.code, 0) << o.out << o.err;
  const auto dds = parseResult(o.out);
  ASSERT_TRUE(dds) << o.out << o.err;
  expectSameRun(*dds, *reference);
  EXPECT_FALSE(reference->fault().empty());
  EXPECT_EQ(dds->fault(), reference->fault());
  EXPECT_TRUE(awaitDomainEmpty(domain).empty()) << describe(domainProcesses(domain));
}

class FaultyEquivalence : public ::testing::TestWithParam<std::size_t> {};

TEST_P(FaultyEquivalence, LaunchEqualsInProcessUnderLatencyAndLoss) {
  Instance instance = kInstances[0];
  instance.algo = kAlgos[GetParam()];
  // The instance's 600 steps, as without faults: identity holds step by step, and ORCA* under
  // delay would otherwise go on to the 30000-step limit. Three agents a process: a fault is drawn
  // per pair of agents, whatever the processes.
  checkFaultyLaunch(instance, kFaults, 210 + static_cast<int>(GetParam()), 3,
                    "eqf-" + instance.algo);
}

INSTANTIATE_TEST_SUITE_P(Algos, FaultyEquivalence, ::testing::Range<std::size_t>(0, 6),
                         [](const ::testing::TestParamInfo<std::size_t>& info) {
                           std::string name = kAlgos[info.param];
                           for (char& c : name)
                             if (c == '-') c = '_';
                           return name;
                         });

TEST(FaultyEquivalenceBlocks, CorcaGapEveryFaultFourAgentsPerProcess) {
  Instance instance = kInstances[0];
  instance.algo = "corca";
  checkFaultyLaunch(instance, kEveryFault, 216, 4, "eqf-block");
}

// The corridor handshake under faults: its tokens ride in their sender's packet, with its fate,
// in-process and over DDS alike (faulty_delivery.h). Domain 217.
TEST(FaultyEquivalenceBlocks, CorcaHandshakeGapUnderLatencyAndLoss) {
  Instance instance = kInstances[0];
  instance.algo = "corca";
  instance.extra = {"--token-protocol", "handshake"};
  checkFaultyLaunch(instance, kFaults, 217, 3, "eqf-handshake");
}

// The corridor handshake over DDS: its tokens travel in the bundles, addressed to every user of
// their corridor, and the run is the in-process one bit for bit. Domains 141 and 142.
TEST(EquivalenceHandshake, CorcaGapOneAgentPerProcess) {
  Instance instance = kInstances[0];
  instance.algo = "corca";
  instance.extra = {"--token-protocol", "handshake"};
  checkLaunch(instance, 141, 1, "eq-handshake");
}

TEST(EquivalenceHandshake, CorcaMapfGapFourAgentsPerProcess) {
  Instance instance = kInstances[0];
  instance.algo = "corca-mapf";
  instance.extra = {"--token-protocol", "handshake"};
  checkLaunch(instance, 142, 4, "eq-handshake-block");
}

}  // namespace
}  // namespace corca::it
