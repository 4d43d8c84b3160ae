// The flags every corca DDS process takes: domain, transport, lease, and how long to wait for
// the others. One definition, so `corca launch` can pass them on unchanged.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "dds/bus_options.h"

namespace corca::dds {

struct ProcessFlags {
  BusOptions bus;
  double waitSeconds = 30.0;  // for the coordinator, the others' ready notes, a step
  std::string logLevel = "warn";
};

void addProcessFlags(CLI::App& app, ProcessFlags& flags);
// The same flags, rendered back for a child process.
std::vector<std::string> processArgs(const ProcessFlags& flags);

}  // namespace corca::dds
