// The flags every corca DDS process takes: domain, transport, lease, and how long to wait for
// the others. One definition, so `corca launch` can pass them on unchanged.
#pragma once

#include <string>
#include <vector>

#include "dds/bus_options.h"

// Declared, not included: most users of these options never see a command line, and CLI11 is
// the costliest header to compile in the tree.
namespace CLI {
class App;
}  // namespace CLI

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
