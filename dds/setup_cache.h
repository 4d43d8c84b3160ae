// The agent's copy of the coordinator's setup on disk (docs/dds-runtime.md, Restart): written
// once the setup has arrived, read instead of waiting for the coordinator when the agent starts
// again, so a robot whose agent process crashed or rebooted rejoins the run on its own.
#pragma once

#include <atomic>
#include <optional>
#include <string>

#include "dds/bus_flags.h"
#include "dds/fleet_setup.h"
#include "dds/participant.h"
#include "idl/corca_messages.h"

namespace corca::dds {

// Writes `setup` to `path` through a temporary file and a rename, so a crash while writing
// leaves the old file or none, never half of one. Throws std::runtime_error naming the path.
void saveSetup(const std::string& path, const idl::FleetSetup& setup);

// The setup kept at `path`; nullopt when there is no such file. Throws InputError naming the
// file when it holds something else.
std::optional<idl::FleetSetup> loadSetup(const std::string& path);

// An agent process's setup: from the cache at `cache` when it is there, else from the
// coordinator on `reader` (then kept in the cache; "" keeps none). `who` names the process in
// the log.
Fleet obtainFleet(eprosima::fastdds::dds::DataReader* reader, Wakeup& wakeup,
                  const ProcessFlags& flags, const std::string& cache,
                  const std::atomic<bool>& stop, const std::string& who);

}  // namespace corca::dds
