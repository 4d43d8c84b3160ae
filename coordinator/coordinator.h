// corca-coordinator: the one-shot pre-processing step of a distributed run (paper, Algorithm 2,
// done once for the fleet; docs/dds-runtime.md). It plans the instance (or takes a plan file),
// publishes the setup, waits until every agent and the sim host have acknowledged it, and exits:
// agents keep their plan, so nothing depends on the coordinator afterwards.
#pragma once

#include <atomic>
#include <optional>
#include <string>

#include "dds/bus_flags.h"
#include "io/flags/instance_flags.h"
#include "io/flags/param_flags.h"

namespace corca::coordinator {

struct CoordinatorOptions {
  dds::ProcessFlags process;
  flags::InstanceFlags instance;
  flags::ParamFlags params;
  std::string planPath;  // empty: plan now
};

int runCoordinator(const CoordinatorOptions& options, const std::atomic<bool>& stop);

}  // namespace corca::coordinator
