#include "tools/corca/sweep/child_result.h"

#include <google/protobuf/util/json_util.h>

namespace corca::cli {

const char* outcomeName(Outcome o) {
  switch (o) {
    case Outcome::kOk:
      return "ok";
    case Outcome::kTimeout:
      return "timeout";
    case Outcome::kCrash:
      return "crash";
    case Outcome::kError:
      return "error";
  }
  return "error";
}

std::optional<proto::RunResult> childResult(const std::string& out) {
  google::protobuf::util::JsonParseOptions options;
  options.ignore_unknown_fields = true;
  std::size_t end = out.size();
  while (end > 0) {
    const auto start = out.rfind('\n', end - 1);
    const std::size_t from = start == std::string::npos ? 0 : start + 1;
    const std::string line = out.substr(from, end - from);
    if (line.find('{') != std::string::npos) {
      proto::RunResult result;
      if (google::protobuf::util::JsonStringToMessage(line, &result, options).ok()) return result;
    }
    if (start == std::string::npos) break;
    end = start;
  }
  return std::nullopt;
}

ChildVerdict judgeChild(const SubprocessResult& r) {
  ChildVerdict v;
  if (r.started) v.result = childResult(r.out);
  if (!r.started) {
    v.outcome = Outcome::kError;
    v.sweepError = r.spawnError;
  } else if (r.timedOut) {
    v.outcome = Outcome::kTimeout;
  } else if (r.signal != 0) {
    v.outcome = Outcome::kCrash;
  } else if (r.exitCode != 0) {
    v.outcome = Outcome::kError;
  } else if (!v.result) {
    v.outcome = Outcome::kError;
    v.sweepError = "the run printed no JSON result";
  } else {
    v.outcome = Outcome::kOk;
  }
  v.solved = v.outcome == Outcome::kOk && v.result->success();
  return v;
}

}  // namespace corca::cli
