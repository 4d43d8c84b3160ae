// corca-agent --id I | --ids A-B: hosts one agent, or a block of agents behind one DDS
// participant (several participants per process is the worst shape for Fast DDS).
#include <CLI/CLI.hpp>
#include <charconv>

#include "agent/agent_conf.h"
#include "agent/agent_process.h"
#include "common/faults/fault_parse.h"
#include "common/robot/frames.h"
#include "common/robot/ros_names.h"
#include "dds/process_main.h"
#include "dds/robot_link.h"

namespace {

bool parseRange(const std::string& text, std::int32_t& first, std::int32_t& count) {
  const auto dash = text.find('-');
  if (dash == std::string::npos) return false;
  std::int32_t last = 0;
  const auto a = std::from_chars(text.data(), text.data() + dash, first);
  const auto b = std::from_chars(text.data() + dash + 1, text.data() + text.size(), last);
  if (a.ec != std::errc() || a.ptr != text.data() + dash || b.ec != std::errc() ||
      b.ptr != text.data() + text.size() || first < 0 || last < first)
    return false;
  count = last - first + 1;
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"corca-agent: the agents of one robot (or a block of simulated ones) over DDS"};
  corca::agent::AgentOptions options;
  std::int32_t id = -1;
  std::string ids;
  auto* idFlag =
      app.add_option("--id", id, "The agent this process hosts")->check(CLI::NonNegativeNumber);
  auto* idsFlag = app.add_option("--ids", ids, "A block of agents A-B (inclusive) to host");
  idFlag->excludes(idsFlag);
  app.add_option("--setup-cache", options.setupCache,
                 "Keep the coordinator's setup in FILE; start from it when FILE exists (restart "
                 "without the coordinator)");
  app.add_option("--clock", options.clock,
                 "lockstep: step when the sim host ticks; wall: run the agents' own loop at 1/dt "
                 "of wall-clock time (docs/realtime.md)")
      ->check(CLI::IsMember({"lockstep", "wall"}));
  app.add_option("--speed", options.speed,
                 "With --clock wall: F times faster than real time (a cycle every dt / F)")
      ->check(CLI::Range(0.01, 100.0));
  app.add_option("--clock-skew-s", options.clockSkew,
                 "With --clock wall: bound on the offset between the robots' clocks (s)")
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--pose-timeout-s", options.poseTimeout,
                 "With --clock wall: run time without a pose after which an agent stops (s)")
      ->check(CLI::Range(0.05, 60.0));
  app.add_option("--odom-origin", options.odomOrigin,
                 "With --clock wall: each robot's odometry origin in the map: start (its start "
                 "pose: odometry that begins at zero) or x,y,yaw (default: the map's origin)");
  app.add_option("--base", options.base,
                 "With --clock wall: the robots' base, holonomic or diff-drive (docs/realtime.md)")
      ->check(CLI::IsMember({"holonomic", "diff-drive"}));
  app.add_option("--actuation-delay-s", options.actuationDelay,
                 "With --clock wall: seconds from a command to the base acting on it")
      ->check(CLI::Range(0.0, 0.09));
  corca::dds::addRobotFlags(app, options.robot);
  std::string fault;
  auto* faultFlag = app.add_option(
      "--fault", fault,
      "Network faults on agent-to-agent messages: in steps (lock-step), or inside the UDP "
      "transport (--clock wall) (docs/resilience.md)");
  corca::dds::addProcessFlags(app, options.process);
  corca::dds::ConfFlags conf;
  corca::dds::addConfFlags(app, conf);
  try {
    if (const auto code = corca::agent::parseAgentCommandLine(app, argc, argv, options, conf))
      return *code;
    // The names every robot's topics hang from: refused here, naming them, before any DDS.
    try {
      corca::dds::interfaceOf(options.robot, 0);
    } catch (const corca::dds::BadRobotInterface& e) {
      throw CLI::ValidationError(e.what());
    }
    if (!options.odomOrigin.empty() && options.robot.poseSource == "map_pose")
      throw CLI::ValidationError("--odom-origin",
                                 "places odometry; --pose-source map_pose poses are in the map");
    if (std::string error; !options.odomOrigin.empty() && options.odomOrigin != "start" &&
                           !corca::robot::parseFrameMap(options.odomOrigin, error))
      throw CLI::ValidationError("--odom-origin", error);
    if (idFlag->count() == 0 && idsFlag->count() == 0) throw CLI::RequiredError("--id or --ids");
    if (idsFlag->count() > 0 && !parseRange(ids, options.first, options.count))
      throw CLI::ValidationError("--ids", "expected A-B with 0 <= A <= B, got '" + ids + "'");
    if (faultFlag->count() > 0) {
      try {
        options.faults = corca::faults::parseFaultSpec(fault);
      } catch (const corca::faults::FaultSpecError& e) {
        throw CLI::ValidationError("--fault", e.what());
      }
      // On the wall clock the faults live in the UDP transport, which shared memory bypasses.
      if (!options.faults.none() && options.clock == "wall" &&
          options.process.bus.transport != "udp")
        throw CLI::ValidationError("--fault",
                                   "with --clock wall acts inside the UDP transport: "
                                   "not with --transport " +
                                       options.process.bus.transport);
    }
    if (idFlag->count() > 0) {
      options.first = id;
      options.count = 1;
    }
    options.process.bus.security = conf.security;
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? corca::kExitOk : corca::kExitUsage;
  }
  return corca::dds::runProcess(
      "corca-agent", options.process.logLevel, [&](const std::atomic<bool>& stop) {
        return options.clock == "wall" ? corca::agent::runWallAgent(options, stop)
                                       : corca::agent::runAgentProcess(options, stop);
      });
}
