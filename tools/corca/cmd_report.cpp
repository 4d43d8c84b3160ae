// `corca report`: the paper's figures and tables from `corca sweep` result lines. The plotting is
// matplotlib's (tools/report/report.py); this command finds that script and its interpreter and
// hands over, so users keep one front door and one set of exit codes.
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include "tools/corca/command.h"

namespace corca::cli {
namespace {

namespace fs = std::filesystem;

// CORCA_REPORT_SCRIPT, then an installed copy next to the binary, then this build's source tree.
std::string reportScript() {
  if (const char* env = std::getenv("CORCA_REPORT_SCRIPT"); env && *env) return env;
  std::vector<fs::path> tried;
  std::error_code error;
  const fs::path self = fs::read_symlink("/proc/self/exe", error);
  if (!error) tried.push_back(self.parent_path() / "../share/corca/report.py");
  tried.push_back(fs::path(CORCA_SOURCE_DIR) / "tools/report/report.py");
  std::string list;
  for (const fs::path& p : tried) {
    if (fs::is_regular_file(p, error)) return p.lexically_normal().string();
    list += (list.empty() ? "" : ", ") + p.lexically_normal().string();
  }
  throw std::runtime_error("cannot find the report script (tried " + list +
                           "; set CORCA_REPORT_SCRIPT)");
}

// Debian's matplotlib lives with Debian's interpreter, which a python3 earlier on PATH (a
// virtualenv, pyenv) may not see; CORCA_PYTHON overrides.
std::string python() {
  if (const char* env = std::getenv("CORCA_PYTHON"); env && *env) return env;
  if (::access("/usr/bin/python3", X_OK) == 0) return "/usr/bin/python3";
  return "python3";
}

}  // namespace

Command addReportCommand(CLI::App& parent) {
  auto results = std::make_shared<std::vector<std::string>>();
  auto outDir = std::make_shared<std::string>();
  auto algos = std::make_shared<std::string>();
  auto ablation = std::make_shared<std::string>();
  auto formats = std::make_shared<std::string>("svg,png");
  Command c;
  c.app = parent.add_subcommand(
      "report",
      "Draw the paper's figures (success, flowtime, runtime, step time per map) and tables from "
      "corca sweep results, as SVG, PNG and Markdown");
  c.app->add_option("results", *results, "Result files of corca sweep (JSON lines)")
      ->required()
      ->check(CLI::ExistingFile);
  c.app->add_option("-o,--out-dir", *outDir, "Directory for figures and summary.md")->required();
  c.app->add_option("--algos", *algos,
                    "Algorithms of the main figure, in order (default: every one present)");
  c.app->add_option("--ablation-algos", *ablation,
                    "Algorithms of the ablation figure (orca,lns-orca,corca-nodrift,corca)");
  c.app->add_option("--formats", *formats, "Picture formats (svg,png)");
  c.run = [results, outDir, algos, ablation, formats]() -> int {
    const std::string script = reportScript();
    const std::string interpreter = python();
    std::vector<std::string> args = {interpreter, script,      "--out-dir",
                                     *outDir,     "--formats", *formats};
    if (!algos->empty()) args.insert(args.end(), {"--algos", *algos});
    if (!ablation->empty()) args.insert(args.end(), {"--ablation-algos", *ablation});
    args.insert(args.end(), results->begin(), results->end());
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    std::fflush(stdout);
    ::execvp(argv[0], argv.data());
    throw std::runtime_error("cannot run " + interpreter + ": " + std::strerror(errno));
  };
  return c;
}

}  // namespace corca::cli
