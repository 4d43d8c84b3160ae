// What became of one child run of a sweep: its outcome and the RunResult it printed, if any.
#pragma once

#include <optional>
#include <string>

#include "io/proto/result.pb.h"
#include "tools/corca/sweep/subprocess.h"

namespace corca::cli {

enum class Outcome { kOk, kTimeout, kCrash, kError };

// "ok", "timeout", "crash", "error": the sweep_status of a result line.
const char* outcomeName(Outcome o);

// The result the child printed: the last stdout line that parses as a RunResult. Fields a newer
// child adds are dropped, not fatal.
std::optional<proto::RunResult> childResult(const std::string& out);

struct ChildVerdict {
  Outcome outcome = Outcome::kError;
  std::optional<proto::RunResult> result;  // what the child printed, when it started
  std::string sweepError;                  // the sweep's own reason, for some errors
  bool solved = false;                     // ok, and every agent at its goal
};

ChildVerdict judgeChild(const SubprocessResult& r);

}  // namespace corca::cli
