// corca-simhost: the shared clock and the referee of a distributed run (docs/dds-runtime.md).
// It learns the process layout from the ready notes, then steps in lock-step: a tick for step k
// once every process has published its bundle of step k, carrying where everyone is (so senders
// can address their next bundle) and how many bundles each process must wait for. It feeds the
// same RunMonitor as the in-process engine with the states it receives, so both end a run at the
// same step with the same result.
#pragma once

#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

#include "dds/bus_flags.h"
#include "dds/robot_flags.h"

namespace corca::simhost {

struct SimHostOptions {
  dds::ProcessFlags process;
  bool realtime = false;      // pace ticks at dt of wall clock instead of as fast as possible
  double speed = 1.0;         // with realtime: a tick every dt / speed
  bool tolerateLoss = false;  // a lost process's agents become static obstacles
  std::string resultPath;     // also write the result line here
  std::string recordPath;     // write the run record here (io/proto/record.proto)
  int recordEvery = 1;
  // wall: the real-time world of a wall-clock fleet (simhost/wall_world.cpp, docs/realtime.md)
  // instead of the lock-step clock. Its bases and referee:
  std::string clock = "lockstep";
  double worldHz = 100.0;          // integration steps per second of run time
  double actuationDelay = 0.02;    // s from a command's arrival to its effect
  double maxAcceleration = 2.0;    // m/s^2
  double poseNoise = 0.01;         // m, standard deviation of each published coordinate
  double commandTimeout = 0.5;     // s without a command after which a base stops
  double makespanFactor = 3.0;     // stop at this times the lock-step makespan (0: never)
  std::string base = "holonomic";  // the robots' base: holonomic or diff-drive
  // Robots whose base another program plays (a real robot, the Cyclone DDS base): the world
  // only watches their odometry (its origin at their start) for the referee.
  std::vector<std::int32_t> externalBases;
  dds::RobotFlags robot;  // the robots' ROS 2 interface, as their agents have it
  // The agents' network faults (corca-agent --fault), echoed into the result; "" for none.
  std::string fault;
};

// Prints the result as one JSON line on stdout (like `corca run`); returns 0 when the run was
// carried out (solved or not), kExitRuntime when it ended because a process was lost.
int runSimHost(const SimHostOptions& options, const std::atomic<bool>& stop);
// The real-time world (--clock wall).
int runWallWorld(const SimHostOptions& options, const std::atomic<bool>& stop);

}  // namespace corca::simhost
