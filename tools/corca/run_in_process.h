// Plans an instance and runs it in-process with a wall clock around each step, optionally
// recording it, and returns the RunResult: `corca run`.
#pragma once

#include <optional>
#include <string>

#include "common/config/params.h"
#include "common/faults/fault_spec.h"
#include "io/instance.h"
#include "io/proto/result.pb.h"

namespace corca::cli {

struct RunOptions {
  std::string recordPath;  // empty: no record
  int recordEvery = 1;
  std::optional<io::SavedPlan> plan;  // none: plan now
  faults::FaultSpec faults;           // on agent-to-agent messages; none by default
};

proto::RunResult runInProcess(const io::Instance& instance, const Params& params,
                              const RunOptions& options);

}  // namespace corca::cli
