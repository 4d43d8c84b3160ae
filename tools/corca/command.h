// The `corca` front door is a set of subcommands; each lives in its own cmd_*.cpp and
// registers itself here so main() stays a dispatcher.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <stdexcept>

namespace corca::cli {

// Documented exit codes (docs/cli.md).
inline constexpr int kExitOk = 0;     // the command completed (a run may still be unsolved)
inline constexpr int kExitUsage = 2;  // unknown flag, missing argument, bad flag value
inline constexpr int kExitInvalidInput =
    3;                                  // malformed or inconsistent map, scenario, config, plan
inline constexpr int kExitRuntime = 4;  // the run could not be carried out (I/O, internal)

// A request the command line accepts syntactically but corca cannot serve (exit 2).
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// CLI11's PositiveNumber reports "not in range 0 to 1.79e308"; this says what is wanted.
inline const CLI::Validator kPositiveInteger(
    [](std::string& value) -> std::string {
      std::size_t used = 0;
      long long n = 0;
      try {
        n = std::stoll(value, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != value.size() || used == 0 || n <= 0)
        return "must be a positive whole number, got '" + value + "'";
      return {};
    },
    "POSITIVE");

struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;
};

Command addRunCommand(CLI::App& parent);
Command addGenGapCommand(CLI::App& parent);
Command addSweepCommand(CLI::App& parent);
Command addBenchCommand(CLI::App& parent);
Command addRenderCommand(CLI::App& parent);
Command addInspectCommand(CLI::App& parent);
Command addPlanCommand(CLI::App& parent);
Command addLaunchCommand(CLI::App& parent);
Command addReplayCommand(CLI::App& parent);
Command addReportCommand(CLI::App& parent);

}  // namespace corca::cli
