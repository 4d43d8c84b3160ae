// corca-coordinator's `--conf FILE` (issue 23, item 2; docs/deploy.md): the instance to plan (or
// the plan to hand out) and the bus, as a CoordinatorConf (io/proto/deploy.proto), read by
// corca-coordinator.service from /etc/corca/coordinator.conf.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>

#include "dds/process_conf.h"

namespace corca::coordinator {

// app.parse, with the keys of --conf's file (the flags of dds::addConfFlags must be added).
// Returns nullopt, or the exit code after the conf's one-line error.
std::optional<int> parseCoordinatorCommandLine(CLI::App& app, int argc, char** argv,
                                               const dds::ConfFlags& flags);

}  // namespace corca::coordinator
