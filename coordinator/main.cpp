// corca-coordinator: plans an instance once and hands the plan to the fleet over DDS.
#include <CLI/CLI.hpp>

#include "coordinator/coordinator.h"
#include "coordinator/coordinator_conf.h"
#include "dds/process_main.h"
#include "io/flags/usage.h"

int main(int argc, char** argv) {
  CLI::App app{"corca-coordinator: computes and distributes the fleet's plan over DDS"};
  corca::coordinator::CoordinatorOptions options;
  options.instance.addTo(app);
  app.add_option("--plan", options.planPath, "Use this plan file (corca plan) instead of planning")
      ->check(CLI::ExistingFile);
  options.params.addTo(app);
  corca::dds::addProcessFlags(app, options.process);
  corca::dds::ConfFlags conf;
  corca::dds::addConfFlags(app, conf);
  try {
    if (const auto code = corca::coordinator::parseCoordinatorCommandLine(app, argc, argv, conf))
      return *code;
    options.process.bus.security = conf.security;
  } catch (const CLI::ParseError& e) {
    return corca::flags::exitAfterParse(app, e);
  }
  return corca::dds::runProcess("corca-coordinator", options.process.logLevel,
                                [&](const std::atomic<bool>& stop) {
                                  return corca::coordinator::runCoordinator(options, stop);
                                });
}
