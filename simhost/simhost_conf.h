// corca-simhost's `--conf FILE` (issue 23, item 2; docs/deploy.md): the sim host's service
// settings as a SimHostConf (io/proto/deploy.proto), read by corca-simhost.service from
// /etc/corca/simhost.conf.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>

#include "dds/process_conf.h"
#include "dds/robot_flags.h"

namespace corca::simhost {

// app.parse, with the keys of --conf's file (the flags of dds::addConfFlags must be added): the
// robot interface's names (`robot`, filled by the parse) are checked at the conf's line.
// Returns nullopt, or the exit code after the conf's one-line error.
std::optional<int> parseSimHostCommandLine(CLI::App& app, int argc, char** argv,
                                           const dds::ConfFlags& flags,
                                           const dds::RobotFlags& robot);

}  // namespace corca::simhost
