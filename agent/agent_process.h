// corca-agent: one process hosting a block of agents (docs/dds-runtime.md). It receives the
// coordinator's setup, then each step: waits for the sim host's tick, gathers the bundles
// addressed to its agents, steps them with the same AgentBlock as the in-process engine, and
// publishes one addressed bundle of their states and tokens. Restarted mid-run, it takes its
// agents back where the sim host last saw them and goes on from there.
#pragma once

#include <atomic>
#include <cstdint>
#include <string>

#include "common/faults/fault_spec.h"
#include "dds/bus_flags.h"
#include "dds/robot_flags.h"

namespace corca::agent {

struct AgentOptions {
  dds::ProcessFlags process;
  std::int32_t first = 0;
  std::int32_t count = 1;
  // Keep the coordinator's setup here, and start from it when it is already there: a restarted
  // agent rejoins its run without the coordinator (docs/dds-runtime.md, Restart).
  std::string setupCache;
  // lockstep: every step waits for the sim host's tick. wall: the agent's own loop at 1/dt of
  // the steady clock (times `speed`), never waiting for anybody (docs/realtime.md).
  std::string clock = "lockstep";
  double speed = 1.0;        // wall clock: run time per wall time
  double clockSkew = 0.01;   // s: bound on the offset between any two robots' clocks
  double poseTimeout = 0.5;  // s of run time without a pose after which the agent is blind
  // The robots' ROS 2 interface (docs/robot-interface.md): the namespace of agent i is the
  // pattern with "{id}" replaced by i; the rest is the same for every robot.
  dds::RobotFlags robot;
  std::string base = "holonomic";  // the robots' base: holonomic or diff-drive
  // Where each robot's odometry frame lies in the map: "" (the map's own origin), "start" (the
  // robot's start: odometry that begins at zero when it is switched on), or "x,y,yaw".
  std::string odomOrigin;
  double actuationDelay = 0.02;  // s from a command to the base acting on it
  // The network faults of agent-to-agent messages. Lock-step: applied on receive exactly as the
  // in-process bus applies them (common/engine/faulty_delivery.h); wall clock: inside the UDP
  // transport, in wall-clock time (dds/fault_transport.h). docs/resilience.md.
  faults::FaultSpec faults;
};

// Runs until the sim host says stop (returns 0) or `stop` is set (returns 130). Throws
// std::runtime_error (or InputError) with a message naming what is missing or inconsistent.
int runAgentProcess(const AgentOptions& options, const std::atomic<bool>& stop);
// The same agents on the wall clock (agent/wall_agent.cpp).
int runWallAgent(const AgentOptions& options, const std::atomic<bool>& stop);

}  // namespace corca::agent
