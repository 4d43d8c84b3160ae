// The agent's copy of the coordinator's setup on disk (docs/dds-runtime.md, Restart): written
// once the setup has arrived, read instead of waiting for the coordinator when the agent starts
// again, so a robot whose agent process crashed or rebooted rejoins the run on its own.
#pragma once

#include <optional>
#include <string>

#include "idl/corca_messages.h"

namespace corca::dds {

// Writes `setup` to `path` through a temporary file and a rename, so a crash while writing
// leaves the old file or none, never half of one. Throws std::runtime_error naming the path.
void saveSetup(const std::string& path, const idl::FleetSetup& setup);

// The setup kept at `path`; nullopt when there is no such file. Throws InputError naming the
// file when it holds something else.
std::optional<idl::FleetSetup> loadSetup(const std::string& path);

}  // namespace corca::dds
