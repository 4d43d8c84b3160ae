// The one place that says how a sweep's run is carried out: `corca run` in-process, or
// `corca launch` over DDS on a domain of its own per worker, so concurrent runs never meet.
#pragma once

#include <string>
#include <vector>

#include "tools/corca/sweep/sweep_plan.h"

namespace corca::cli {

// The child's command line; `self` is its argv[0], `domain` is used by the dds runtime only.
std::vector<std::string> childArgv(const std::string& self, const PlannedRun& run,
                                   const SweepSpec& spec,
                                   const std::vector<std::string>& passthrough, int domain);

// This binary's path, for `ps` and error messages; the program executed is always /proc/self/exe.
std::string selfPath();

}  // namespace corca::cli
