// The corca command line: every command on one CLI11 app, and errors turned into exit codes.
#include "tools/corca/app_main.h"

#include <exception>
#include <iostream>
#include <vector>

#include "common/map/input_error.h"
#include "tools/corca/command.h"

namespace corca::cli {

int appMain(int argc, char** argv) {
  CLI::App app{"corca: collision- and deadlock-free navigation for robot fleets (C-ORCA* family)"};
  app.set_version_flag("--version", std::string("corca ") + CORCA_VERSION);
  app.require_subcommand(1);
  std::vector<Command> commands = {
      addRunCommand(app),    addGenGapCommand(app),  addSweepCommand(app), addBenchCommand(app),
      addRenderCommand(app), addInspectCommand(app), addPlanCommand(app),  addReplayCommand(app),
      addReportCommand(app), addLaunchCommand(app),  addKeysCommand(app)};
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return corca::flags::exitAfterParse(app, e);
  }
  try {
    for (Command& c : commands)
      if (c.app->parsed()) return c.run();
  } catch (const corca::flags::UsageError& e) {
    std::cerr << "corca: usage error: " << e.what() << "\n";
    return corca::kExitUsage;
  } catch (const corca::InputError& e) {
    std::cerr << "corca: error: " << e.what() << "\n";
    return corca::kExitInvalidInput;
  } catch (const std::exception& e) {
    std::cerr << "corca: runtime error: " << e.what() << "\n";
    return corca::kExitRuntime;
  }
  return corca::kExitUsage;
}

}  // namespace corca::cli
