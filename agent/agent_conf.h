// corca-agent's `--conf FILE` (issue 23, item 2; docs/deploy.md): the robot's service settings
// as an AgentConf (io/proto/deploy.proto), read by corca-agent@<id>.service from
// /etc/corca/agent-<id>.conf. Its keys are the agent's flags (robot_ns is --robot-ns).
#pragma once

#include <CLI/CLI.hpp>
#include <optional>

#include "agent/agent_process.h"
#include "dds/process_conf.h"

namespace corca::agent {

// app.parse, with the keys of --conf's file (the flags of dds::addConfFlags must be added): the
// robot interface's names are checked at the conf's line. Returns nullopt, or the exit code
// after the conf's one-line error (dds/process_conf.h).
std::optional<int> parseAgentCommandLine(CLI::App& app, int argc, char** argv,
                                         const AgentOptions& options, const dds::ConfFlags& flags);

}  // namespace corca::agent
