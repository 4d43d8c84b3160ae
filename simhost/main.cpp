// corca-simhost: steps the shared clock of a distributed run and prints its result.
#include <CLI/CLI.hpp>

#include "dds/process_main.h"
#include "simhost/sim_host.h"

int main(int argc, char** argv) {
  CLI::App app{"corca-simhost: the clock and referee of a corca run over DDS"};
  corca::simhost::SimHostOptions options;
  auto* realtime =
      app.add_flag("--realtime", options.realtime,
                   "Pace steps at dt of wall-clock time instead of as fast as the agents go");
  app.add_option("--speed", options.speed,
                 "With --realtime: F times faster than real time (a step every dt / F)")
      ->check(CLI::PositiveNumber)
      ->needs(realtime);
  app.add_flag("--tolerate-loss", options.tolerateLoss,
               "Keep going when an agent process vanishes; its agents become static obstacles");
  app.add_option("--result", options.resultPath, "Also write the result line to this file");
  app.add_option("--record", options.recordPath, "Write the run record here (as corca run does)");
  app.add_option("--record-every", options.recordEvery, "Record one frame every K steps (1)")
      ->check(CLI::PositiveNumber);
  corca::dds::addProcessFlags(app, options.process);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? corca::kExitOk : corca::kExitUsage;
  }
  return corca::dds::runProcess(
      "corca-simhost", options.process.logLevel,
      [&](const std::atomic<bool>& stop) { return corca::simhost::runSimHost(options, stop); });
}
