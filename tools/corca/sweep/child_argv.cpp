#include "tools/corca/sweep/child_argv.h"

#include <filesystem>
#include <system_error>

namespace corca::cli {

std::vector<std::string> childArgv(const std::string& self, const PlannedRun& run,
                                   const SweepSpec& spec,
                                   const std::vector<std::string>& passthrough, int domain) {
  const bool dds = spec.runtime == "dds";
  std::vector<std::string> argv = {
      self,       dds ? "launch" : "run",     "--map",  run.mapPath, "--scen", run.scenPath,
      "--agents", std::to_string(run.agents), "--algo", run.algo,    "--json"};
  if (dds) {
    argv.push_back("--domain");
    argv.push_back(std::to_string(domain));
  }
  if (spec.maxSteps) {
    argv.push_back("--max-steps");
    argv.push_back(std::to_string(*spec.maxSteps));
  }
  argv.insert(argv.end(), passthrough.begin(), passthrough.end());
  return argv;
}

std::string selfPath() {
  std::error_code error;
  const auto path = std::filesystem::read_symlink("/proc/self/exe", error);
  return error ? std::string("corca") : path.string();
}

}  // namespace corca::cli
