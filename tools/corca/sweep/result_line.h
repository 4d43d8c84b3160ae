// The line a sweep appends to its results file for one run (docs/cli.md, corca sweep): the
// child's RunResult under the planned identity, or, for a run that printed none, that identity
// alone; then the sweep's own fields.
#pragma once

#include <cstddef>
#include <string>

#include "tools/corca/sweep/child_result.h"
#include "tools/corca/sweep/subprocess.h"
#include "tools/corca/sweep/sweep_plan.h"

namespace corca::cli {

// How much of a failed child's stderr the line keeps.
inline constexpr std::size_t kStderrTail = 500;

// One JSON object, no newline. Throws std::runtime_error when a value cannot be printed.
std::string resultLine(const PlannedRun& run, const std::string& runtime, int jobs,
                       const SubprocessResult& r, const ChildVerdict& verdict);

}  // namespace corca::cli
