// corca-agent's `--conf FILE` (issue 23, item 2; docs/deploy.md): the robot's service settings
// as an AgentConf (io/proto/deploy.proto), read by corca-agent@<id>.service from
// /etc/corca/agent-<id>.conf, and the robot-interface flags a conf sets (pose and command
// topics and their types).
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "agent/agent_process.h"
#include "dds/process_conf.h"

namespace corca::agent {

struct AgentConfFlags {
  dds::ConfFlags conf;
  std::string poseSource = "odom";    // --pose-source: odom or map_pose
  std::string commandType = "twist";  // --command-type: twist or twist_stamped
};

// Adds --conf, --security, --pose-topic, --command-topic, --pose-source and --command-type.
void addAgentConfFlags(CLI::App& app, AgentOptions& options, AgentConfFlags& flags);

// app.parse, with the keys of --conf's file; then fills options.robot from the flags above.
// Returns nullopt, or the exit code after the conf's one-line error (dds/process_conf.h).
std::optional<int> parseAgentCommandLine(CLI::App& app, int argc, char** argv,
                                         AgentOptions& options, AgentConfFlags& flags);

}  // namespace corca::agent
