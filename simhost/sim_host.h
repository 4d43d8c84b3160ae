// corca-simhost: the shared clock and the referee of a distributed run (docs/dds-runtime.md).
// It learns the process layout from the ready notes, then steps in lock-step: a tick for step k
// once every process has published its bundle of step k, carrying where everyone is (so senders
// can address their next bundle) and how many bundles each process must wait for. It feeds the
// same RunMonitor as the in-process engine with the states it receives, so both end a run at the
// same step with the same result.
#pragma once

#include <atomic>
#include <string>

#include "dds/bus_flags.h"

namespace corca::simhost {

struct SimHostOptions {
  dds::ProcessFlags process;
  bool realtime = false;      // pace ticks at dt of wall clock instead of as fast as possible
  double speed = 1.0;         // with realtime: a tick every dt / speed
  bool tolerateLoss = false;  // a lost process's agents become static obstacles
  std::string resultPath;     // also write the result line here
  std::string recordPath;     // write the run record here (io/proto/record.proto)
  int recordEvery = 1;
};

// Prints the result as one JSON line on stdout (like `corca run`); returns 0 when the run was
// carried out (solved or not), kExitRuntime when it ended because a process was lost.
int runSimHost(const SimHostOptions& options, const std::atomic<bool>& stop);

}  // namespace corca::simhost
