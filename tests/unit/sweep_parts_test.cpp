// The pure parts of `corca sweep` (tools/corca/sweep/); tests/cli/sweep_test.cpp runs the whole.
#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
#include <set>
#include <sstream>

#include "common/map/input_error.h"
#include "tools/corca/sweep/child_argv.h"
#include "tools/corca/sweep/child_result.h"
#include "tools/corca/sweep/json_fields.h"
#include "tools/corca/sweep/progress.h"
#include "tools/corca/sweep/result_line.h"
#include "tools/corca/sweep/run_flags_check.h"
#include "tools/corca/sweep/utf8_tail.h"
#include "tools/corca/sweep/worker_pool.h"

namespace corca::cli {
namespace {

TEST(Utf8Tail, KeepsWholeCharactersAndMarksBrokenBytes) {
  EXPECT_EQ(validUtf8Tail("abcdef", 3), "def");
  EXPECT_EQ(validUtf8Tail("ab", 10), "ab");
  // "é" is two bytes; a cut in its middle starts after it.
  EXPECT_EQ(validUtf8Tail("x\xC3\xA9y", 2), "y");
  EXPECT_EQ(validUtf8Tail("x\xC3\xA9y", 3), "\xC3\xA9y");
  EXPECT_EQ(validUtf8Tail("a\xFF"
                          "b",
                          10),
            "a?b");
  EXPECT_EQ(validUtf8Tail("a\xE2\x82", 10), "a??");  // a sequence cut short at the end
}

SubprocessResult exited(int code, const std::string& out) {
  SubprocessResult r;
  r.started = true;
  r.exitCode = code;
  r.out = out;
  return r;
}

TEST(ChildResult, TakesTheLastLineThatIsARunResult) {
  const auto result =
      childResult("log {not json}\n{\"steps\":5,\"success\":true}\n{\"steps\":7,\"novel\":1}\n");
  ASSERT_TRUE(result.has_value());
  EXPECT_EQ(result->steps(), 7);  // an unknown field is dropped, not fatal
  EXPECT_FALSE(childResult("no result here\n").has_value());
}

TEST(ChildResult, JudgesEachWayARunCanEnd) {
  EXPECT_EQ(judgeChild(exited(0, "{\"success\":true}")).outcome, Outcome::kOk);
  EXPECT_TRUE(judgeChild(exited(0, "{\"success\":true}")).solved);
  EXPECT_FALSE(judgeChild(exited(0, "{\"success\":false}")).solved);
  const ChildVerdict silent = judgeChild(exited(0, ""));
  EXPECT_EQ(silent.outcome, Outcome::kError);
  EXPECT_EQ(silent.sweepError, "the run printed no JSON result");
  EXPECT_EQ(judgeChild(exited(3, "")).outcome, Outcome::kError);
  SubprocessResult crashed = exited(-1, "");
  crashed.signal = 11;
  EXPECT_EQ(judgeChild(crashed).outcome, Outcome::kCrash);
  SubprocessResult slow = crashed;
  slow.timedOut = true;
  EXPECT_EQ(judgeChild(slow).outcome, Outcome::kTimeout);
  SubprocessResult unborn;
  unborn.spawnError = "fork: no memory";
  EXPECT_EQ(judgeChild(unborn).outcome, Outcome::kError);
  EXPECT_EQ(judgeChild(unborn).sweepError, "fork: no memory");
  EXPECT_STREQ(outcomeName(Outcome::kTimeout), "timeout");
}

TEST(JsonFields, AppendsInTheOrderGivenWithProtobufsEscaping) {
  JsonFields fields;
  fields.add("b", std::string("say \"hi\""));
  fields.add("a", 2.0);
  fields.addNull("c");
  EXPECT_EQ(fields.appendedTo("{}"), "{\"b\":\"say \\\"hi\\\"\",\"a\":2,\"c\":null}");
  EXPECT_EQ(fields.appendedTo("{\"x\":1}"),
            "{\"x\":1,\"b\":\"say \\\"hi\\\"\",\"a\":2,\"c\":null}");
  EXPECT_EQ(JsonFields{}.appendedTo("{\"x\":1}"), "{\"x\":1}");
}

PlannedRun plannedRun() {
  PlannedRun run;
  run.instance = 3;
  run.mapPath = "data/maps/m.map";
  run.scenPath = "data/scens/m-3.scen";
  run.agents = 10;
  run.algo = "corca";
  return run;
}

TEST(ResultLine, AnOkRunIsItsResultUnderThePlannedIdentity) {
  const SubprocessResult r = exited(0, "{\"map\":\"other.map\",\"steps\":9,\"success\":true}\n");
  const std::string line = resultLine(plannedRun(), "inprocess", 2, r, judgeChild(r));
  EXPECT_NE(line.find("\"map\":\"m.map\""), std::string::npos) << line;
  EXPECT_NE(line.find("\"steps\":9"), std::string::npos) << line;
  EXPECT_NE(line.find(",\"instance\":3,\"map_path\":\"data/maps/m.map\",\"scen_path\":"
                      "\"data/scens/m-3.scen\",\"sweep_status\":\"ok\",\"sweep_jobs\":2}"),
            std::string::npos)
      << line;
  EXPECT_EQ(line.find("stderr"), std::string::npos) << line;
}

TEST(ResultLine, AFailedRunSaysHowWithoutLookingLikeAResult) {
  SubprocessResult r = exited(3, "");
  r.err = "corca: error: bad map\n";
  const std::string line = resultLine(plannedRun(), "dds", 1, r, judgeChild(r));
  EXPECT_EQ(line.find("\"steps\""), std::string::npos) << line;
  EXPECT_NE(line.find("\"algo\":\"corca\",\"runtime\":\"dds\",\"instance\":3"), std::string::npos)
      << line;
  EXPECT_NE(line.find("\"sweep_status\":\"error\",\"sweep_jobs\":1,\"exit_code\":3,\"signal\":null,"
                      "\"stderr\":\"corca: error: bad map\\n\"}"),
            std::string::npos)
      << line;
}

TEST(Progress, CountsFailuresAndUnsolvedAndEstimatesPerBatch) {
  EXPECT_EQ(formatDuration(42.4), "42s");
  EXPECT_EQ(formatDuration(187), "3m07s");
  EXPECT_EQ(formatDuration(7500), "2h05m");
  ProgressTally tally(4, 2);
  tally.record(Outcome::kOk, false, 10.0);
  tally.record(Outcome::kTimeout, false, 30.0);
  // Two left at a mean of 20 s, two at a time: one batch.
  EXPECT_EQ(tally.line(false), "2/4 runs, 1 failed, 1 unsolved, ETA 20s");
  EXPECT_EQ(tally.line(true).substr(0, 33), "[###############...............] ");
  tally.record(Outcome::kOk, true, 1.0);
  tally.record(Outcome::kCrash, false, 1.0);
  EXPECT_EQ(tally.line(false), "4/4 runs, 2 failed, 1 unsolved");
  EXPECT_EQ(tally.summary(5),
            "done 4, skipped 5 (already present), ok 2 (of which unsolved 1), timeouts 1, "
            "crashes 1, errors 0");
}

TEST(ChildArgv, RunsInProcessOrOverDdsOnTheWorkersDomain) {
  SweepSpec spec;
  const std::vector<std::string> extra = {"--radius", "0.25"};
  EXPECT_EQ(childArgv("corca", plannedRun(), spec, extra, 107),
            (std::vector<std::string>{"corca", "run", "--map", "data/maps/m.map", "--scen",
                                      "data/scens/m-3.scen", "--agents", "10", "--algo", "corca",
                                      "--json", "--radius", "0.25"}));
  spec.runtime = "dds";
  spec.maxSteps = 500;
  EXPECT_EQ(childArgv("corca", plannedRun(), spec, {}, 107),
            (std::vector<std::string>{"corca", "launch", "--map", "data/maps/m.map", "--scen",
                                      "data/scens/m-3.scen", "--agents", "10", "--algo", "corca",
                                      "--json", "--domain", "107", "--max-steps", "500"}));
}

TEST(WorkerPool, RunsEveryTaskOnceOnItsSlots) {
  std::mutex mutex;
  std::multiset<std::size_t> tasks;
  std::set<int> slots;
  const std::atomic<int> noStop{0};
  runWorkers(20, 3, noStop, [&](std::size_t task, int slot) {
    const std::lock_guard lock(mutex);
    tasks.insert(task);
    slots.insert(slot);
    return true;
  });
  ASSERT_EQ(tasks.size(), 20u);
  for (std::size_t t = 0; t < 20; ++t) EXPECT_EQ(tasks.count(t), 1u) << t;
  for (int s : slots) EXPECT_TRUE(s >= 0 && s < 3) << s;
}

TEST(WorkerPool, AWorkerThatSaysStopTakesNoMore) {
  std::atomic<int> stop{0};
  std::atomic<int> ran{0};
  runWorkers(10, 1, stop, [&](std::size_t task, int) {
    ++ran;
    return task < 3;
  });
  EXPECT_EQ(ran, 4);
  stop = 1;
  runWorkers(10, 2, stop, [&](std::size_t, int) {
    ++ran;
    return true;
  });
  EXPECT_EQ(ran, 4);
}

TEST(RunFlagsCheck, PassesRunParametersAndRefusesTheSweepsOwn) {
  std::ostringstream err;
  EXPECT_TRUE(checkRunFlags({"--radius", "0.25", "--dt", "0.05"}, err)) << err.str();
  EXPECT_TRUE(checkRunFlags({}, err));
  EXPECT_FALSE(checkRunFlags({"--algo", "corca"}, err));
  EXPECT_NE(err.str().find("give --algo as --algos before --"), std::string::npos) << err.str();
  err.str("");
  EXPECT_FALSE(checkRunFlags({"radius"}, err));
  EXPECT_NE(err.str().find("unexpected argument 'radius'"), std::string::npos) << err.str();
  err.str("");
  EXPECT_FALSE(checkRunFlags({"--map", "x.map"}, err));
  EXPECT_NE(err.str().find("run flags after --"), std::string::npos) << err.str();
  EXPECT_THROW(checkRunFlags({"--max-speed", "-1"}, err), std::runtime_error);
}

}  // namespace
}  // namespace corca::cli
