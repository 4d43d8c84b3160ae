// `corca run --fault` (issue 22, docs/resilience.md): a small data instance under 200 ms of
// latency and 10% loss completes without contact for ORCA* and C-ORCA*, the result echoes the
// spec, a fault-free spec changes nothing, and a bad spec is one line naming its token, exit 2.
#include <gtest/gtest.h>

#include <string>

#include "tests/cli/run_corca.h"

namespace corca::cli_test {
namespace {

const std::string kFaultInstance =
    "run --map data/maps/random-64-64-10.map --scen data/scens/random-64-64-10-random-1.scen "
    "--agents 10 --json";

// A field of a one-line JSON result, as text ("" when absent).
std::string faultField(const std::string& json, const std::string& key) {
  const std::string quoted = "\"" + key + "\":";
  const auto at = json.find(quoted);
  if (at == std::string::npos) return "";
  const auto from = at + quoted.size();
  return json.substr(from, json.find_first_of(",}", from) - from);
}

TEST(FaultRun, LateAndLostStatesCostTimeNotContactsForOrcaAndCorca) {
  for (const char* algo : {"orca", "corca"}) {
    const Output clean = run(kFaultInstance + " --algo " + algo);
    const Output faulty =
        run(kFaultInstance + " --algo " + algo + " --fault latency=200ms,loss=10%");
    ASSERT_EQ(clean.code, 0) << clean.text;
    ASSERT_EQ(faulty.code, 0) << faulty.text;
    EXPECT_EQ(faultField(faulty.text, "success"), "true") << algo << ": " << faulty.text;
    EXPECT_EQ(faultField(faulty.text, "collisions_agent"), "0") << algo;
    EXPECT_EQ(faultField(faulty.text, "collisions_obstacle"), "0") << algo;
    EXPECT_NE(faulty.text.find("\"fault\":\"latency=0.2s,loss=0.1\""), std::string::npos)
        << algo << ": " << faulty.text;
    EXPECT_EQ(faultField(clean.text, "fault"), "") << algo;
    // The faults acted: the run is not the fault-free one.
    EXPECT_NE(faultField(faulty.text, "flowtime"), faultField(clean.text, "flowtime")) << algo;
  }
}

TEST(FaultRun, AFaultFreeSpecIsTheFaultFreeRun) {
  const Output clean = run(kFaultInstance + " --algo corca");
  for (const char* spec : {"none", "latency=0ms,loss=0%", "seed=7"}) {
    const Output same = run(kFaultInstance + " --algo corca --fault " + spec);
    ASSERT_EQ(same.code, 0) << same.text;
    for (const char* key : {"steps", "flowtime", "makespan", "arrivals", "fault"})
      EXPECT_EQ(faultField(same.text, key), faultField(clean.text, key)) << spec << " " << key;
  }
}

TEST(FaultRun, ABadSpecNamesItsTokenAndExitsTwo) {
  const std::pair<const char*, const char*> cases[] = {
      {"loss=150%", "fault token 'loss=150%': a probability must be within [0, 1]"},
      {"latency=100ms,dup=-0.5", "fault token 'dup=-0.5': a probability must be within [0, 1]"},
      {"latency=-5ms", "fault token 'latency=-5ms': a duration must not be negative"},
      {"latency=5", "fault token 'latency=5': a duration needs a unit"},
      {"lag=5ms", "fault token 'lag=5ms': unknown key 'lag'"},
      {"loss", "fault token 'loss': expected key=value"},
  };
  for (const auto& [spec, message] : cases) {
    const Output r = run(kFaultInstance + " --fault '" + spec + "'");
    EXPECT_EQ(r.code, 2) << spec << ": " << r.text;
    EXPECT_NE(r.text.find(message), std::string::npos) << spec << ": " << r.text;
    EXPECT_EQ(r.text.find('\n'), r.text.size() - 1) << "one line: " << r.text;
  }
  const Output sweep =
      run("sweep --out /dev/null --maps data/maps/random-64-64-10.map --agents 5 --instances 1 "
          "--fault loss=2");
  EXPECT_EQ(sweep.code, 2) << sweep.text;
  EXPECT_NE(sweep.text.find("fault token 'loss=2'"), std::string::npos) << sweep.text;
}

}  // namespace
}  // namespace corca::cli_test
