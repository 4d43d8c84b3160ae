// The bad-input corpus (issue 24, item 2): every case of tests/data/bad/cases.txt runs the real
// `corca` binary and must end within 10 s with its exit code and exactly one line on stderr that
// holds every one of its needles, print nothing on stdout, and leave its scratch directory as it
// found it (no input overwritten, no half-written output, no temporary file left behind).
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

// Named as well as anonymous: unity builds put this file beside the other CLI tests' helpers.
namespace corpus {
namespace {

namespace fs = std::filesystem;

struct Case {
  std::string name;
  int code = 0;
  std::vector<std::string> needles;
  std::string args;
};

std::string trim(const std::string& s) {
  const auto begin = s.find_first_not_of(" \t");
  if (begin == std::string::npos) return "";
  return s.substr(begin, s.find_last_not_of(" \t") - begin + 1);
}

std::vector<std::string> split(const std::string& s, char by) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(s);
  while (std::getline(in, part, by)) parts.push_back(trim(part));
  return parts;
}

const fs::path kSource = CORCA_SOURCE_DIR;
const fs::path kBad = kSource / "tests/data/bad";

// Read once, when the tests are listed; a malformed line becomes a case that fails, naming it.
std::vector<Case> loadCases() {
  std::vector<Case> cases;
  std::ifstream in(kBad / "cases.txt");
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (trim(line).empty() || trim(line)[0] == '#') continue;
    // The arguments are everything after the third '|', so they may hold '|' themselves.
    std::vector<std::string> fields;
    std::size_t at = 0;
    for (int i = 0; i < 3 && at != std::string::npos; ++i) {
      const auto bar = line.find('|', at);
      fields.push_back(trim(line.substr(at, bar == std::string::npos ? bar : bar - at)));
      at = bar == std::string::npos ? bar : bar + 1;
    }
    Case c;
    if (fields.size() != 3 || at == std::string::npos) {
      c.name = "malformed_line_" + std::to_string(number);
      c.code = -1;
      cases.push_back(c);
      continue;
    }
    c.name = fields[0];
    for (char& ch : c.name)
      if (ch == '-') ch = '_';
    c.code = std::stoi(fields[1]);
    c.needles = split(fields[2], ';');
    c.args = trim(line.substr(at));
    cases.push_back(c);
  }
  return cases;
}

std::string readAll(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string replaceAll(std::string s, const std::string& from, const std::string& to) {
  for (auto at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
  return s;
}

// What the scratch directory holds before a case: its copies' bytes, and the special files.
const char* const kCopies[] = {"tiny.map", "tiny.scen", "tiny.rec"};
const char* const kFifos[] = {"fifo.map",  "fifo.scen", "fifo.txtpb",
                              "fifo.plan", "fifo.rec",  "fifo.jsonl"};

fs::path seed() {
  static std::atomic<int> counter{0};
  const fs::path dir = fs::temp_directory_path() / ("corca-corpus-" + std::to_string(::getpid()) +
                                                    "-" + std::to_string(counter++));
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const char* name : kCopies) fs::copy_file(kBad / name, dir / name);
  for (const char* name : kFifos) ::mkfifo((dir / name).c_str(), 0600);
  fs::create_symlink("/dev/full", dir / "full.svg");
  return dir;
}

class BadInputCorpus : public ::testing::TestWithParam<Case> {};

TEST_P(BadInputCorpus, GivesItsExitCodeAndOneLine) {
  const Case& c = GetParam();
  ASSERT_GE(c.code, 0) << "tests/data/bad/cases.txt: " << c.name << ": expected "
                       << "name | exit code | needles | arguments";
  const fs::path dir = seed();
  const std::string args =
      replaceAll(replaceAll(c.args, "$BAD", kBad.string()), "$TMP", dir.string());
  const fs::path out = dir.parent_path() / (dir.filename().string() + ".stdout");
  const fs::path err = dir.parent_path() / (dir.filename().string() + ".stderr");
  const std::string command = "cd '" + kSource.string() + "' && timeout -k 5 10 '" + CORCA_BIN +
                              "' " + args + " </dev/null >'" + out.string() + "' 2>'" +
                              err.string() + "'";
  const int status = std::system(command.c_str());
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  const std::string stdoutText = readAll(out);
  std::string stderrText = readAll(err);
  fs::remove(out);
  fs::remove(err);
  const std::string describe = "corca " + args + "\nexit " + std::to_string(code) +
                               "\n--- stdout ---\n" + stdoutText + "--- stderr ---\n" + stderrText +
                               "--------------";
  EXPECT_NE(code, 124) << "hung (killed after 10 s)\n" << describe;
  EXPECT_EQ(code, c.code) << describe;
  if (c.code == 0) {
    for (const std::string& needle : c.needles)
      EXPECT_NE(stdoutText.find(needle), std::string::npos) << "stdout lacks '" << needle << "'\n"
                                                            << describe;
  } else {
    EXPECT_EQ(stdoutText, "") << describe;
    // CLI11 follows its one error line with a fixed hint; that hint is not a second error.
    stderrText = replaceAll(stderrText, "Run with --help for more information.\n", "");
    ASSERT_EQ(std::count(stderrText.begin(), stderrText.end(), '\n'), 1)
        << "expected exactly one line on stderr\n"
        << describe;
    for (const std::string& needle : c.needles)
      EXPECT_NE(stderrText.find(needle), std::string::npos) << "stderr lacks '" << needle << "'\n"
                                                            << describe;
    for (const char* name : kCopies)
      EXPECT_EQ(readAll(dir / name), readAll(kBad / name)) << name << " changed\n" << describe;
    std::size_t entries = 0;
    for (const auto& entry : fs::directory_iterator(dir)) {
      (void)entry;
      ++entries;
    }
    EXPECT_EQ(entries, std::size(kCopies) + std::size(kFifos) + 1)
        << "a file was left in " << dir << "\n"
        << describe;
  }
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Cases, BadInputCorpus, ::testing::ValuesIn(loadCases()),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           return info.param.name;
                         });

}  // namespace
}  // namespace corpus
