// End-to-end tests of `corca run`: the real binary on real and deliberately broken files
// (tests/data/bad/). Every bad input must give its documented exit code (docs/cli.md) and exactly
// one line on stderr that names the file and the line (or the agent) at fault.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

constexpr int kExitOk = 0;
constexpr int kExitUsage = 2;
constexpr int kExitInvalidInput = 3;

// Fixtures, relative to the source directory (the binary runs there).
const std::string kBad = "tests/data/bad/";
const std::string kTinyMap = kBad + "tiny.map";
const std::string kTinyScen = kBad + "tiny.scen";

std::string shellQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string readAll(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// Lines without terminators; a final newline does not make an extra empty line.
std::vector<std::string> splitLines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

struct Result {
  int code = -1;  // exit status; 128 + signal when killed; 124 when it hung (timeout)
  std::string out;
  std::string err;

  std::string describe() const {
    return "exit " + std::to_string(code) + "\n--- stdout ---\n" + out + "--- stderr ---\n" + err +
           "--------------";
  }
};

// Runs `corca <args>` in the source directory with a time limit, capturing both streams.
Result runCorca(const std::string& args) {
  static std::atomic<int> counter{0};
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() /
      ("corca-cli-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
  std::filesystem::create_directories(dir);
  const std::filesystem::path outPath = dir / "stdout";
  const std::filesystem::path errPath = dir / "stderr";
  const std::string command = "cd " + shellQuote(CORCA_SOURCE_DIR) + " && timeout -k 5 120 " +
                              shellQuote(CORCA_BIN) + " " + args + " </dev/null >" +
                              shellQuote(outPath.string()) + " 2>" + shellQuote(errPath.string());
  const int status = std::system(command.c_str());
  Result r;
  if (status == -1) {
    r.code = -1;
  } else if (WIFEXITED(status)) {
    r.code = WEXITSTATUS(status);
  } else if (WIFSIGNALED(status)) {
    r.code = 128 + WTERMSIG(status);
  }
  r.out = readAll(outPath);
  r.err = readAll(errPath);
  std::filesystem::remove_all(dir);
  return r;
}

std::string runArgs(const std::string& map, const std::string& scen, int agents,
                    const std::string& extra = "") {
  std::string args = "run --map " + shellQuote(map) + " --scen " + shellQuote(scen) + " --agents " +
                     std::to_string(agents);
  if (!extra.empty()) args += " " + extra;
  return args;
}

bool contains(const std::string& haystack, const std::string& needle) {
  return haystack.find(needle) != std::string::npos;
}

// The contract for bad input: the exit code, nothing on stdout, and exactly one line on stderr
// containing every one of `needles` (the first is usually "file:line: ").
void expectOneError(const Result& r, int code, const std::vector<std::string>& needles) {
  EXPECT_EQ(r.code, code) << r.describe();
  EXPECT_EQ(r.out, "") << r.describe();
  const std::vector<std::string> lines = splitLines(r.err);
  ASSERT_EQ(lines.size(), 1u) << "expected exactly one line on stderr\n" << r.describe();
  for (const std::string& needle : needles) {
    EXPECT_TRUE(contains(lines[0], needle)) << "stderr lacks '" << needle << "'\n" << r.describe();
  }
}

void expectInvalidInput(const Result& r, const std::vector<std::string>& needles) {
  expectOneError(r, kExitInvalidInput, needles);
  if (!r.err.empty()) {
    EXPECT_EQ(r.err.rfind("corca: error: ", 0), 0u) << r.describe();
  }
}

// CLI11 follows its one error line with a fixed hint line; that hint is not a second error.
void expectUsageError(const Result& r, const std::vector<std::string>& needles) {
  Result withoutHint = r;
  const std::string hint = "Run with --help for more information.\n";
  const auto at = withoutHint.err.find(hint);
  if (at != std::string::npos) withoutHint.err.erase(at, hint.size());
  expectOneError(withoutHint, kExitUsage, needles);
}

// ---- maps ----------------------------------------------------------------------------------

TEST(RunErrors, MapWrongHeaderLine) {
  const Result r = runCorca(runArgs(kBad + "bad-header.map", kTinyScen, 1));
  expectInvalidInput(r, {"bad-header.map:2: ", "height"});
}

TEST(RunErrors, MapMissingHeaderLine) {
  const Result r = runCorca(runArgs(kBad + "bad-no-map-line.map", kTinyScen, 1));
  expectInvalidInput(r, {"bad-no-map-line.map:4: ", "'map'"});
}

TEST(RunErrors, MapRaggedRow) {
  const Result r = runCorca(runArgs(kBad + "bad-ragged.map", kTinyScen, 1));
  expectInvalidInput(r, {"bad-ragged.map:7: ", "5 characters", "expected 6"});
}

TEST(RunErrors, MapUnknownCharacter) {
  const Result r = runCorca(runArgs(kBad + "bad-char.map", kTinyScen, 1));
  expectInvalidInput(r, {"bad-char.map:6: ", "'X'", "column 3"});
}

TEST(RunErrors, MapFewerRowsThanHeight) {
  const Result r = runCorca(runArgs(kBad + "bad-short.map", kTinyScen, 1));
  expectInvalidInput(r, {"bad-short.map:8: ", "3 rows", "height is 5"});
}

// ---- scenarios -----------------------------------------------------------------------------

TEST(RunErrors, ScenWrongVersionLine) {
  const Result r = runCorca(runArgs(kTinyMap, kBad + "bad-version.scen", 1));
  expectInvalidInput(r, {"bad-version.scen:1: ", "version 1"});
}

TEST(RunErrors, ScenWrongColumnCount) {
  const Result r = runCorca(runArgs(kTinyMap, kBad + "bad-columns.scen", 1));
  expectInvalidInput(r, {"bad-columns.scen:3: ", "9 tab-separated columns, got 8"});
}

TEST(RunErrors, ScenStartOutOfBounds) {
  const Result r = runCorca(runArgs(kTinyMap, kBad + "bad-start-oob.scen", 2));
  expectInvalidInput(r, {"bad-start-oob.scen:3: ", "agent 1", "start", "outside the map"});
}

TEST(RunErrors, ScenStartOnBlockedCell) {
  const Result r = runCorca(runArgs(kTinyMap, kBad + "bad-start-blocked.scen", 2));
  expectInvalidInput(r, {"bad-start-blocked.scen:3: ", "agent 1", "start", "blocked cell (1, 1)"});
}

TEST(RunErrors, ScenGoalOnBlockedCell) {
  const Result r = runCorca(runArgs(kTinyMap, kBad + "bad-goal-blocked.scen", 2));
  expectInvalidInput(r, {"bad-goal-blocked.scen:3: ", "agent 1", "goal", "blocked cell (3, 3)"});
}

TEST(RunErrors, ScenarioStartTooCloseToWall) {
  // corca's own format, continuous coordinates: (2.1, 1.5) is 0.1 m from blocked cell (1, 1).
  // Its "line" is the 1-based agent number.
  const Result r = runCorca(runArgs(kTinyMap, kBad + "bad-too-close.scenario", 2));
  expectInvalidInput(r, {"bad-too-close.scenario:2: ", "agent 1", "start", "closer than the radius",
                         "blocked cell (1, 1)"});
}

TEST(RunErrors, ScenarioTooCloseTakesTheRadiusFlag) {
  // With a smaller radius the same start is legal and the run goes ahead.
  const Result r =
      runCorca(runArgs(kTinyMap, kBad + "bad-too-close.scenario", 2, "--radius 0.05 --json"));
  EXPECT_EQ(r.code, kExitOk) << r.describe();
}

TEST(RunErrors, ScenDuplicateStarts) {
  const Result r = runCorca(runArgs(kTinyMap, kBad + "bad-dup-starts.scen", 3));
  expectInvalidInput(r, {"bad-dup-starts.scen:4: ", "agent 0", "agent 2", "starts"});
}

TEST(RunErrors, ScenDuplicateGoals) {
  const Result r = runCorca(runArgs(kTinyMap, kBad + "bad-dup-goals.scen", 3));
  expectInvalidInput(r, {"bad-dup-goals.scen:4: ", "agent 1 (line 3)", "agent 2", "goals"});
}

TEST(RunErrors, ScenUnreachableGoal) {
  const Result r = runCorca(runArgs(kBad + "walled.map", kBad + "bad-unreachable.scen", 2));
  expectInvalidInput(r, {"bad-unreachable.scen:3: ", "agent 1", "unreachable"});
}

TEST(RunErrors, MoreAgentsThanTheScenarioHolds) {
  const Result r = runCorca(runArgs(kTinyMap, kTinyScen, 4));
  expectInvalidInput(r, {"tiny.scen: ", "asked for 4 agents", "holds 3"});
}

TEST(RunErrors, ScenMapNameMismatch) {
  const Result r = runCorca(runArgs(kTinyMap, kBad + "bad-map-name.scen", 1));
  expectInvalidInput(r, {"bad-map-name.scen:2: ", "other.map", "tiny.map"});
}

TEST(RunErrors, ScenMapSizeMismatch) {
  const Result r = runCorca(runArgs(kTinyMap, kBad + "bad-map-size.scen", 1));
  expectInvalidInput(r, {"bad-map-size.scen:2: ", "8x5", "6x5"});
}

// ---- config files --------------------------------------------------------------------------

TEST(RunErrors, ConfigSyntaxError) {
  const Result r =
      runCorca(runArgs(kTinyMap, kTinyScen, 1, "--config " + kBad + "bad-syntax.txtpb"));
  expectInvalidInput(r, {"bad-syntax.txtpb:2: "});
}

TEST(RunErrors, ConfigUnknownField) {
  const Result r =
      runCorca(runArgs(kTinyMap, kTinyScen, 1, "--config " + kBad + "bad-unknown-field.txtpb"));
  expectInvalidInput(r, {"bad-unknown-field.txtpb:3: ", "speed"});
}

TEST(RunErrors, ConfigBadValue) {
  const Result r =
      runCorca(runArgs(kTinyMap, kTinyScen, 1, "--config " + kBad + "bad-max-speed.txtpb"));
  expectInvalidInput(r, {"bad-max-speed.txtpb:2: ", "max_speed", "positive"});
}

TEST(RunErrors, ConfigBadValueOfFieldWhoseNameExtendsAnother) {
  // Line 1 sets time_horizon_obst (fine), line 2 sets time_horizon: -1 (bad): line 2 is at fault.
  const Result r =
      runCorca(runArgs(kTinyMap, kTinyScen, 1, "--config " + kBad + "bad-time-horizon.txtpb"));
  expectInvalidInput(r, {"bad-time-horizon.txtpb:2: ", "time_horizon"});
}

TEST(RunErrors, ConfigUnknownAlgorithm) {
  const Result r = runCorca(runArgs(kTinyMap, kTinyScen, 1, "--config " + kBad + "bad-algo.txtpb"));
  expectInvalidInput(r, {"bad-algo.txtpb:3: ", "unknown algorithm", "fastest"});
}

TEST(RunErrors, FlagUnknownAlgorithm) {
  const Result r = runCorca(runArgs(kTinyMap, kTinyScen, 1, "--algo fastest"));
  expectUsageError(r, {"--algo", "unknown algorithm", "fastest"});
}

TEST(RunErrors, FlagBadValue) {
  // Range rules are checked on the effective parameters; a bad flag value is a usage error that
  // names the flag (docs/cli.md).
  const Result r = runCorca(runArgs(kTinyMap, kTinyScen, 1, "--max-speed -1"));
  expectUsageError(r, {"--max-speed", "positive"});
}

TEST(RunErrors, FlagMaxStepsBeyondInt32IsRejected) {
  // 2^32 + 1 does not fit the config's int32 max_steps; it must not silently become 1.
  const Result r = runCorca(runArgs(kTinyMap, kTinyScen, 1, "--max-steps 4294967297 --json"));
  EXPECT_NE(r.code, kExitOk) << r.describe();
  EXPECT_TRUE(r.code == kExitUsage || r.code == kExitInvalidInput) << r.describe();
  EXPECT_FALSE(contains(r.out, "\"max_steps\":1,")) << r.describe();
  const std::vector<std::string> lines = splitLines(r.err);
  ASSERT_GE(lines.size(), 1u) << r.describe();
  EXPECT_TRUE(contains(lines[0], "max-steps") || contains(lines[0], "max_steps")) << r.describe();
  EXPECT_FALSE(contains(lines[0], "must be positive")) << "4294967297 is positive\n"
                                                       << r.describe();
}

// ---- usage ---------------------------------------------------------------------------------

TEST(RunErrors, UnknownFlag) {
  const Result r = runCorca(runArgs(kTinyMap, kTinyScen, 1, "--no-such-flag"));
  expectUsageError(r, {"--no-such-flag"});
}

TEST(RunErrors, MissingRequiredFlag) {
  const Result r = runCorca("run --map " + kTinyMap + " --scen " + kTinyScen);
  expectUsageError(r, {"--agents", "required"});
}

TEST(RunErrors, NonNumericAgents) {
  const Result r = runCorca("run --map " + kTinyMap + " --scen " + kTinyScen + " --agents five");
  expectUsageError(r, {"--agents", "five"});
}

TEST(RunErrors, NonNumericAgentsMessageIsReadable) {
  // The error should say the value is not a number, not print a 300-digit range.
  const Result r = runCorca("run --map " + kTinyMap + " --scen " + kTinyScen + " --agents five");
  const std::vector<std::string> lines = splitLines(r.err);
  ASSERT_GE(lines.size(), 1u) << r.describe();
  EXPECT_LT(lines[0].size(), 200u) << r.describe();
  EXPECT_FALSE(contains(lines[0], "not in range")) << r.describe();
}

TEST(RunErrors, ZeroAgents) {
  const Result r = runCorca(runArgs(kTinyMap, kTinyScen, 0));
  expectUsageError(r, {"--agents", "0"});
}

TEST(RunErrors, MissingMapFile) {
  // CLI11's ExistingFile check rejects it before corca reads anything: a usage error (exit 2).
  const Result r = runCorca(runArgs(kBad + "no-such.map", kTinyScen, 1));
  expectUsageError(r, {"--map", "no-such.map", "does not exist"});
}

TEST(RunErrors, NoSubcommand) {
  const Result r = runCorca("");
  EXPECT_EQ(r.code, kExitUsage) << r.describe();
}

// ---- success -------------------------------------------------------------------------------

TEST(Run, JsonResultOnRealBenchmark) {
  const Result r = runCorca(
      "run --map data/maps/random-64-64-10.map --scen data/scens/random-64-64-10-random-1.scen "
      "--agents 5 --json");
  ASSERT_EQ(r.code, kExitOk) << r.describe();
  const std::vector<std::string> lines = splitLines(r.out);
  ASSERT_EQ(lines.size(), 1u) << r.describe();
  const std::string& json = lines[0];
  EXPECT_EQ(json.front(), '{') << json;
  EXPECT_EQ(json.back(), '}') << json;
  EXPECT_TRUE(contains(json, "\"success\":true")) << json;
  EXPECT_TRUE(contains(json, "\"agents\":5")) << json;
  EXPECT_TRUE(contains(json, "\"map\":\"random-64-64-10.map\"")) << json;
  EXPECT_TRUE(contains(json, "\"config\":{")) << json;
  EXPECT_TRUE(contains(json, "\"radius\":0.3")) << json;
  EXPECT_TRUE(contains(json, "\"algo\":\"orca\"")) << json;
  EXPECT_TRUE(contains(json, "\"max_speed\":1")) << json;
}

TEST(RunErrors, FlagBadMapfStallWindow) {
  const Result r =
      runCorca(runArgs(kTinyMap, kTinyScen, 1, "--algo orca-mapf --mapf-stall-window 0"));
  expectUsageError(r, {"--mapf-stall-window", "positive"});
}

// The -MAPF variants run (they were a usage error before the fallback existed) and report the
// fallback's metrics; on a gap that plain ORCA* cannot pass with 50 agents the fallback solves.
TEST(Run, OrcaMapfReportsFallbackMetrics) {
  const Result r = runCorca(
      "run --map data/maps/gap-64-64.map --scen data/scens/gap/gap-64-64-1.scen --agents 50 "
      "--algo orca-mapf --json");
  ASSERT_EQ(r.code, kExitOk) << r.describe();
  EXPECT_TRUE(contains(r.out, "\"algo\":\"orca-mapf\"")) << r.out;
  EXPECT_TRUE(contains(r.out, "\"success\":true")) << r.out;
  EXPECT_TRUE(contains(r.out, "\"mapf_calls\":")) << r.out;
  EXPECT_FALSE(contains(r.out, "\"mapf_calls\":0,")) << r.out;
  EXPECT_TRUE(contains(r.out, "\"mapf_solve_ms\":")) << r.out;
  EXPECT_TRUE(contains(r.out, "\"mapf_stall_window\":250")) << r.out;
}

TEST(Run, CorcaMapfRuns) {
  const Result r = runCorca(
      "run --map data/maps/random-64-64-10.map --scen data/scens/random-64-64-10-random-1.scen "
      "--agents 10 --algo corca-mapf --json");
  ASSERT_EQ(r.code, kExitOk) << r.describe();
  EXPECT_TRUE(contains(r.out, "\"algo\":\"corca-mapf\"")) << r.out;
  EXPECT_TRUE(contains(r.out, "\"success\":true")) << r.out;
}

TEST(Run, ConfigFileAndFlagsAreEchoedFlagsWin) {
  // The file sets radius, max_speed and seed; --max-speed overrides the file, --dt adds to it.
  const Result r = runCorca(
      "run --map data/maps/random-64-64-10.map --scen data/scens/random-64-64-10-random-1.scen "
      "--agents 3 --json --config tests/data/run-config.txtpb --max-speed 1.5 --dt 0.05");
  ASSERT_EQ(r.code, kExitOk) << r.describe();
  const std::vector<std::string> lines = splitLines(r.out);
  ASSERT_EQ(lines.size(), 1u) << r.describe();
  const std::string& json = lines[0];
  EXPECT_TRUE(contains(json, "\"radius\":0.25")) << json;    // file
  EXPECT_TRUE(contains(json, "\"seed\":7")) << json;         // file
  EXPECT_TRUE(contains(json, "\"max_speed\":1.5")) << json;  // flag over file's 0.8
  EXPECT_FALSE(contains(json, "\"max_speed\":0.8")) << json;
  EXPECT_TRUE(contains(json, "\"dt\":0.05")) << json;           // flag only
  EXPECT_TRUE(contains(json, "\"time_horizon\":5.4")) << json;  // default
}

TEST(Run, SummaryWithoutJson) {
  const Result r = runCorca(runArgs(kTinyMap, kTinyScen, 3));
  ASSERT_EQ(r.code, kExitOk) << r.describe();
  EXPECT_TRUE(contains(r.out, "tiny.map")) << r.describe();
  EXPECT_TRUE(contains(r.out, "3 agents")) << r.describe();
}

TEST(Run, CorcaScenarioFormat) {
  const Result r = runCorca(runArgs(kTinyMap, kBad + "tiny.scenario", 2, "--json"));
  ASSERT_EQ(r.code, kExitOk) << r.describe();
  EXPECT_TRUE(contains(r.out, "\"scen\":\"tiny.scenario\"")) << r.describe();
}

// Every long flag that `corca run` registers: its own (cmd_run.cpp), the instance's and --config
// (io/flags/), and one per row of the parameter table (common/config/param_table.cpp), read from
// the sources so a newly added flag is covered too.
std::vector<std::string> runFlagsInSource() {
  std::vector<std::string> flags;
  for (const char* file :
       {"tools/corca/cmd_run.cpp", "io/flags/instance_flags.cpp", "io/flags/param_flags.cpp"}) {
    const std::string text = readAll(std::filesystem::path(CORCA_SOURCE_DIR) / file);
    for (const std::string call : {"add_option(\"", "add_flag(\""}) {
      for (auto at = text.find(call); at != std::string::npos; at = text.find(call, at + 1)) {
        const auto begin = text.find("--", at + call.size());
        const auto end = text.find_first_of("\",", begin);
        if (begin == std::string::npos || end == std::string::npos) continue;
        flags.push_back(text.substr(begin, end - begin));
      }
    }
  }
  const std::string table =
      readAll(std::filesystem::path(CORCA_SOURCE_DIR) / "common/config/param_table.cpp");
  const std::string row = "\", &Params::";
  for (auto at = table.find(row); at != std::string::npos; at = table.find(row, at + 1)) {
    const auto begin = table.rfind("{\"", at) + 2;
    std::string flag = "--" + table.substr(begin, at - begin);
    std::replace(flag.begin(), flag.end(), '_', '-');
    flags.push_back(flag);
  }
  return flags;
}

TEST(Run, HelpMentionsEveryFlag) {
  const Result r = runCorca("run --help");
  ASSERT_EQ(r.code, kExitOk) << r.describe();
  std::vector<std::string> flags = {"--map",
                                    "--scen",
                                    "--agents",
                                    "--json",
                                    "--record",
                                    "--record-every",
                                    "--picture",
                                    "--config",
                                    "--algo",
                                    "--radius",
                                    "--safety-margin",
                                    "--max-speed",
                                    "--dt",
                                    "--observation-range",
                                    "--max-neighbours",
                                    "--time-horizon",
                                    "--time-horizon-obst",
                                    "--obstacle-range",
                                    "--goal-tolerance",
                                    "--waypoint-tolerance",
                                    "--max-steps",
                                    "--stall-window",
                                    "--stall-speed",
                                    "--cell-size",
                                    "--seed",
                                    "--help"};
  const std::vector<std::string> fromSource = runFlagsInSource();
  EXPECT_GE(fromSource.size(), 30u);
  flags.insert(flags.end(), fromSource.begin(), fromSource.end());
  for (const std::string& flag : flags) {
    // Followed by a blank, a comma or '=' so "--record" is not found inside "--record-every".
    const bool found = contains(r.out, flag + " ") || contains(r.out, flag + ",") ||
                       contains(r.out, flag + "=") || contains(r.out, flag + "\n");
    EXPECT_TRUE(found) << "run --help lacks " << flag << "\n" << r.describe();
  }
}

}  // namespace
