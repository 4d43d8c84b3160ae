// `corca sweep` end to end: the real binary, real maps, real child runs.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace {

namespace fs = std::filesystem;

struct Outcome {
  int exitCode = -1;
  std::string err;
};

class SweepTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("corca-sweep-" + std::string(info->name()) + "-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  // From the source root, since the default scenario pattern is relative to it; exec, so that a
  // signal sent to the shell's pid reaches the sweep itself.
  std::string commandLine(const std::string& args) const {
    return "cd '" + std::string(CORCA_SOURCE_DIR) + "' && exec '" + CORCA_BIN + "' sweep " + args;
  }

  Outcome sweep(const std::string& args) const {
    const std::string errPath = path("stderr.txt");
    const int status = std::system((commandLine(args) + " >/dev/null 2>'" + errPath + "'").c_str());
    Outcome o;
    o.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    o.err = read(errPath);
    return o;
  }

  static std::string read(const std::string& file) {
    std::ifstream in(file);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }

  static std::vector<std::string> lines(const std::string& file) {
    std::ifstream in(file);
    std::vector<std::string> result;
    for (std::string line; std::getline(in, line);)
      if (!line.empty()) result.push_back(line);
    return result;
  }

  void write(const std::string& name, const std::string& text) const {
    std::ofstream(path(name)) << text;
  }

  fs::path dir_;
};

const char* const kTiny =
    "--maps data/maps/random-64-64-10.map --agents 5,10 --instances 1-2 --algos orca "
    "--max-steps 200 --jobs 2";

std::string identity(int instance, int agents) {
  return "\"map\":\"random-64-64-10.map\",\"scen\":\"random-64-64-10-random-" +
         std::to_string(instance) + ".scen\",\"agents\":" + std::to_string(agents) +
         ",\"algo\":\"orca\"";
}

TEST_F(SweepTest, TinySweepWritesOneLinePerRunAndResumes) {
  const std::string out = path("results.jsonl");
  const Outcome first = sweep(std::string(kTiny) + " --out '" + out + "'");
  ASSERT_EQ(first.exitCode, 0) << first.err;
  const std::vector<std::string> written = lines(out);
  ASSERT_EQ(written.size(), 4u);
  for (const std::string& line : written) {
    EXPECT_NE(line.find("\"sweep_status\":\"ok\""), std::string::npos) << line;
    EXPECT_NE(line.find("\"version\":\""), std::string::npos) << line;
    EXPECT_NE(line.find("\"map_path\":\"data/maps/random-64-64-10.map\""), std::string::npos);
    // Step times that do not depend on how many runs shared the machine, and how many did.
    EXPECT_NE(line.find("\"step_cpu_ms_mean\":"), std::string::npos) << line;
    EXPECT_NE(line.find("\"sweep_jobs\":"), std::string::npos) << line;
  }
  for (int agents : {5, 10}) {
    for (int instance : {1, 2}) {
      int found = 0;
      for (const std::string& line : written) {
        if (line.find(identity(instance, agents)) != std::string::npos &&
            line.find("\"instance\":" + std::to_string(instance)) != std::string::npos)
          ++found;
      }
      EXPECT_EQ(found, 1) << "instance " << instance << ", " << agents << " agents";
    }
  }

  const Outcome again = sweep(std::string(kTiny) + " --out '" + out + "'");
  ASSERT_EQ(again.exitCode, 0) << again.err;
  EXPECT_EQ(lines(out).size(), 4u);
  EXPECT_NE(again.err.find("skipped 4"), std::string::npos) << again.err;
}

TEST_F(SweepTest, RunOverTheTimeLimitIsRecordedAsTimeout) {
  const std::string out = path("results.jsonl");
  const auto start = std::chrono::steady_clock::now();
  const Outcome o = sweep(
      "--maps data/maps/warehouse-20-40-10-2-1.map --agents 200 --instances 1 --algos orca "
      "--time-limit 1 --out '" +
      out + "'");
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_EQ(o.exitCode, 0) << o.err;
  const std::vector<std::string> written = lines(out);
  ASSERT_EQ(written.size(), 1u);
  EXPECT_NE(written[0].find("\"sweep_status\":\"timeout\""), std::string::npos) << written[0];
  EXPECT_NE(written[0].find("\"signal\":9"), std::string::npos) << written[0];
  EXPECT_NE(written[0].find("\"agents\":200"), std::string::npos) << written[0];
  EXPECT_NE(written[0].find("\"version\":\""), std::string::npos) << written[0];
  EXPECT_LT(seconds, 10.0);
  EXPECT_NE(o.err.find("timeouts 1"), std::string::npos) << o.err;
}

TEST_F(SweepTest, UsageErrorsExit2) {
  const std::string out = " --out '" + path("results.jsonl") + "'";
  EXPECT_EQ(sweep(std::string(kTiny) + out + " --no-such-flag").exitCode, 2);
  EXPECT_EQ(sweep(std::string(kTiny)).exitCode, 2);  // no --out
  EXPECT_EQ(sweep(std::string(kTiny) + out + " --instances 3-1").exitCode, 2);
  EXPECT_EQ(sweep(std::string(kTiny) + out + " -- --map x.map").exitCode, 2);
  const Outcome runtime = sweep(std::string(kTiny) + out + " --runtime carrier-pigeon");
  EXPECT_EQ(runtime.exitCode, 2);
  EXPECT_NE(runtime.err.find("unknown runtime"), std::string::npos) << runtime.err;
  EXPECT_FALSE(fs::exists(path("results.jsonl")));
}

// The same sweep over DDS (every run a real corca launch) gives the in-process results.
TEST_F(SweepTest, DdsRuntimeGivesTheInProcessResults) {
  const std::string inprocess = path("inprocess.jsonl");
  const std::string dds = path("dds.jsonl");
  const char* const tiny =
      "--maps data/maps/random-64-64-10.map --agents 6 --instances 1-2 --algos orca,corca "
      "--max-steps 150 --jobs 2";
  ASSERT_EQ(sweep(std::string(tiny) + " --out '" + inprocess + "'").exitCode, 0);
  const Outcome o =
      sweep(std::string(tiny) + " --runtime dds --domain-base 140 --out '" + dds + "'");
  ASSERT_EQ(o.exitCode, 0) << o.err;
  const auto field = [](const std::string& line, const std::string& key) {
    const auto at = line.find("\"" + key + "\":");
    if (at == std::string::npos) return std::string("missing");
    const auto start = at + key.size() + 3;
    return line.substr(start, line.find_first_of(",}", start) - start);
  };
  const auto keyed = [&](const std::string& file) {
    std::map<std::string, std::string> out;
    for (const std::string& line : lines(file))
      out[field(line, "scen") + field(line, "algo")] =
          field(line, "steps") + " " + field(line, "flowtime") + " " + field(line, "stop_reason");
    return out;
  };
  const auto a = keyed(inprocess);
  const auto b = keyed(dds);
  ASSERT_EQ(a.size(), 4u);
  EXPECT_EQ(a, b);
  for (const std::string& line : lines(dds))
    EXPECT_NE(line.find("\"runtime\":\"dds\""), std::string::npos) << line;
}

TEST_F(SweepTest, BadSweepFileLineExits3NamingTheLine) {
  write("bad.sweep",
        "# a sweep\n"
        "maps = data/maps/random-64-64-10.map\n"
        "agents: 5\n");
  const Outcome o = sweep("--sweep '" + path("bad.sweep") + "' --out '" + path("r.jsonl") + "'");
  EXPECT_EQ(o.exitCode, 3);
  EXPECT_NE(o.err.find("bad.sweep:3:"), std::string::npos) << o.err;
}

TEST_F(SweepTest, SweepFileWithFlagOverridesAndRunFlags) {
  write("gap.sweep",
        "maps = data/maps/gap-64-64.map\n"
        "scen_pattern = gap-64-64=data/scens/gap/gap-64-64-{i}.scen\n"
        "agents = 2, 3\n"
        "instances = 1\n"
        "algos = orca\n"
        "max_steps = 20  # keep it short\n");
  const std::string out = path("results.jsonl");
  const Outcome o =
      sweep("--sweep '" + path("gap.sweep") + "' --agents 2 --out '" + out + "' -- --radius 0.25");
  ASSERT_EQ(o.exitCode, 0) << o.err;
  const std::vector<std::string> written = lines(out);
  ASSERT_EQ(written.size(), 1u);
  EXPECT_NE(written[0].find("\"scen_path\":\"data/scens/gap/gap-64-64-1.scen\""), std::string::npos)
      << written[0];
  EXPECT_NE(written[0].find("\"agents\":2"), std::string::npos);
  EXPECT_NE(written[0].find("\"radius\":0.25"), std::string::npos);
  EXPECT_NE(written[0].find("\"max_steps\":20"), std::string::npos);
}

TEST_F(SweepTest, MalformedExistingLineIsReportedAndSkipped) {
  const std::string out = path("results.jsonl");
  write("results.jsonl", "{\"map\":\"random-64-64-10.map\"\nthis is not json\n");
  const Outcome o = sweep(
      "--maps data/maps/random-64-64-10.map --agents 5 --instances 1 --algos orca "
      "--max-steps 20 --out '" +
      out + "'");
  ASSERT_EQ(o.exitCode, 0) << o.err;
  EXPECT_NE(o.err.find("results.jsonl:1:"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("results.jsonl:2:"), std::string::npos) << o.err;
  const std::vector<std::string> written = lines(out);
  ASSERT_EQ(written.size(), 3u);
  EXPECT_EQ(written[1], "this is not json");
  EXPECT_NE(written[2].find("\"sweep_status\":\"ok\""), std::string::npos) << written[2];
}

// Whether a process whose parent is `parent` exists (from the ppid field of /proc/<pid>/stat).
bool hasChildProcess(pid_t parent) {
  for (const auto& entry : std::filesystem::directory_iterator("/proc")) {
    const std::string name = entry.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream stat(entry.path() / "stat");
    std::string line;
    if (!std::getline(stat, line)) continue;
    // pid (comm) state ppid ...: comm may hold spaces, so read after its closing parenthesis.
    const std::size_t close = line.rfind(')');
    if (close == std::string::npos) continue;
    std::istringstream rest(line.substr(close + 1));
    char state = 0;
    pid_t ppid = 0;
    if (rest >> state >> ppid && ppid == parent) return true;
  }
  return false;
}

TEST_F(SweepTest, InterruptKillsRunsAndExits130) {
  const std::string out = path("results.jsonl");
  std::string command = commandLine(
      "--maps data/maps/warehouse-20-40-10-2-1.map --agents 200 --instances 1-2 --algos orca "
      "--jobs 2 --out '" +
      out + "' 2>/dev/null");
  std::string shell = "/bin/sh";
  std::string dashC = "-c";
  char* argv[] = {shell.data(), dashC.data(), command.data(), nullptr};
  pid_t pid = 0;
  ASSERT_EQ(::posix_spawn(&pid, argv[0], nullptr, nullptr, argv, environ), 0);
  // Interrupted once its runs are under way (a child process exists; the stop signals are in
  // place before the first is started), however slowly it starts on a loaded machine.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!hasChildProcess(pid) && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_TRUE(hasChildProcess(pid)) << "the sweep started no run within 60 s";
  ASSERT_EQ(::kill(pid, SIGINT), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  // Interrupted runs are not results: the resumed sweep must redo them.
  EXPECT_TRUE(lines(out).empty());
}

}  // namespace
