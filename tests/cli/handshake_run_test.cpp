// In-process runs under the corridor handshake (`--token-protocol handshake`, issue 21 item 1;
// docs/corridor-tokens.md, "How the tracker drives the handshake"): Gap and warehouse instances
// solved with no corridor conflict, the protocol echoed into the result, and a bad name refused.
#include <gtest/gtest.h>

#include <string>

#include "tests/cli/run_corca.h"

namespace {

using corca::cli_test::Output;
using corca::cli_test::run;

// The number after "key": in a one-line JSON result; -1 when absent.
double field(const std::string& json, const std::string& key) {
  const std::size_t at = json.find("\"" + key + "\":");
  if (at == std::string::npos) return -1.0;
  return std::stod(json.substr(at + key.size() + 3));
}

void expectSolvedWithoutConflicts(const std::string& instance, const std::string& algo) {
  const Output r =
      run("run " + instance + " --algo " + algo + " --token-protocol handshake --json");
  ASSERT_EQ(r.code, 0) << r.text;
  EXPECT_NE(r.text.find("\"stop_reason\":\"solved\""), std::string::npos) << r.text;
  EXPECT_EQ(field(r.text, "corridor_conflicts"), 0.0) << r.text;
  EXPECT_NE(r.text.find("\"token_protocol\":\"handshake\""), std::string::npos) << r.text;
}

TEST(HandshakeRun, GapSolvedWithoutCorridorConflicts) {
  const std::string gap =
      "--map data/maps/gap-64-64.map --scen data/scens/gap/gap-64-64-1.scen --agents 40";
  expectSolvedWithoutConflicts(gap, "corca");
  expectSolvedWithoutConflicts(gap, "corca-mapf");
}

TEST(HandshakeRun, WarehouseSolvedWithoutCorridorConflicts) {
  const std::string warehouse =
      "--map data/maps/warehouse-20-40-10-2-1.map "
      "--scen data/scens/warehouse-20-40-10-2-1-random-1.scen --agents 50";
  expectSolvedWithoutConflicts(warehouse, "corca");
  expectSolvedWithoutConflicts(warehouse, "corca-mapf");
}

TEST(HandshakeRun, AnUnknownProtocolIsOneLineAndExit2) {
  const Output r =
      run("run --map data/maps/gap-64-64.map --scen data/scens/gap/gap-64-64-1.scen --agents 2 "
          "--token-protocol tick");
  EXPECT_EQ(r.code, 2) << r.text;
  EXPECT_NE(r.text.find("--token-protocol"), std::string::npos) << r.text;
  EXPECT_NE(r.text.find("'tick'"), std::string::npos) << r.text;
}

}  // namespace
