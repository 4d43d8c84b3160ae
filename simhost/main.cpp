// corca-simhost: steps the shared clock of a distributed run and prints its result.
#include <CLI/CLI.hpp>

#include "common/faults/fault_parse.h"
#include "common/robot/ros_names.h"
#include "dds/process_main.h"
#include "dds/robot_link.h"
#include "simhost/sim_host.h"
#include "simhost/simhost_conf.h"

int main(int argc, char** argv) {
  CLI::App app{"corca-simhost: the clock and referee of a corca run over DDS"};
  corca::simhost::SimHostOptions options;
  app.add_flag("--realtime", options.realtime,
               "Pace steps at dt of wall-clock time instead of as fast as the agents go");
  app.add_option("--clock", options.clock,
                 "lockstep: the shared clock of a lock-step run; wall: the "
                 "real-time world of a wall-clock fleet (docs/realtime.md)")
      ->check(CLI::IsMember({"lockstep", "wall"}));
  app.add_option("--speed", options.speed,
                 "With --realtime or --clock wall: F times faster than real time")
      ->check(CLI::Range(0.01, 100.0));
  app.add_option("--world-hz", options.worldHz,
                 "With --clock wall: integration steps per second of run time")
      ->check(CLI::Range(10.0, 10000.0));
  app.add_option("--actuation-delay-s", options.actuationDelay,
                 "With --clock wall: seconds from a command's arrival to its effect")
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--max-acceleration", options.maxAcceleration,
                 "With --clock wall: the bases' acceleration limit (m/s^2)")
      ->check(CLI::Range(0.1, 100.0));
  app.add_option("--pose-noise", options.poseNoise,
                 "With --clock wall: standard deviation of the published poses (m)")
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--command-timeout-s", options.commandTimeout,
                 "With --clock wall: a base without a command this long stops")
      ->check(CLI::Range(0.05, 60.0));
  app.add_option("--makespan-factor", options.makespanFactor,
                 "With --clock wall: stop at this multiple of the lock-step makespan (0: never)")
      ->check(CLI::Range(0.0, 100.0));
  app.add_flag("--tolerate-loss", options.tolerateLoss,
               "Keep going when an agent process vanishes; its agents become static obstacles");
  app.add_option("--result", options.resultPath, "Also write the result line to this file");
  app.add_option("--record", options.recordPath, "Write the run record here (as corca run does)");
  app.add_option("--record-every", options.recordEvery, "Record one frame every K steps (1)")
      ->check(CLI::PositiveNumber);
  app.add_option("--base", options.base,
                 "With --clock wall: the robots' base, holonomic or diff-drive")
      ->check(CLI::IsMember({"holonomic", "diff-drive"}));
  app.add_option("--external-bases", options.externalBases,
                 "With --clock wall: agents whose base another program plays; the world only "
                 "watches their odometry (origin at their start)")
      ->delimiter(',')
      ->check(CLI::NonNegativeNumber);
  corca::dds::addRobotFlags(app, options.robot);
  std::string fault;
  app.add_option("--fault", fault,
                 "The agents' network faults (corca-agent --fault), echoed into the result");
  corca::dds::addProcessFlags(app, options.process);
  corca::dds::ConfFlags conf;
  corca::dds::addConfFlags(app, conf);
  try {
    if (const auto code =
            corca::simhost::parseSimHostCommandLine(app, argc, argv, conf, options.robot))
      return *code;
    // The names every robot's topics hang from: refused here, naming them, before any DDS.
    try {
      corca::dds::interfaceOf(options.robot, 0);
    } catch (const corca::dds::BadRobotInterface& e) {
      throw CLI::ValidationError(e.what());
    }
    options.process.bus.security = conf.security;
    if (!fault.empty()) {
      try {
        const corca::faults::FaultSpec spec = corca::faults::parseFaultSpec(fault);
        if (!spec.none()) options.fault = corca::faults::describe(spec);
      } catch (const corca::faults::FaultSpecError& e) {
        throw CLI::ValidationError("--fault", e.what());
      }
    }
    if (app.count("--speed") > 0 && !options.realtime && options.clock != "wall")
      throw CLI::ValidationError("--speed", "needs --realtime or --clock wall");
    if (options.realtime && options.clock == "wall")
      throw CLI::ValidationError("--realtime",
                                 "is lock-step pacing; --clock wall runs in real time already");
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? corca::kExitOk : corca::kExitUsage;
  }
  return corca::dds::runProcess(
      "corca-simhost", options.process.logLevel, [&](const std::atomic<bool>& stop) {
        return options.clock == "wall" ? corca::simhost::runWallWorld(options, stop)
                                       : corca::simhost::runSimHost(options, stop);
      });
}
