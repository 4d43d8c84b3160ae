// The `corca` front door is a set of subcommands; each lives in its own cmd_*.cpp and
// registers itself here so main() stays a dispatcher.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

#include "io/flags/usage.h"
#include "io/process/exit_codes.h"

namespace corca::cli {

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
Command addKeysCommand(CLI::App& parent);

}  // namespace corca::cli
