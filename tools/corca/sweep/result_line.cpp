#include "tools/corca/sweep/result_line.h"

#include "io/result_io.h"
#include "tools/corca/sweep/json_fields.h"
#include "tools/corca/sweep/utf8_tail.h"

namespace corca::cli {

std::string resultLine(const PlannedRun& run, const std::string& runtime, int jobs,
                       const SubprocessResult& r, const ChildVerdict& verdict) {
  JsonFields extra;
  std::string base = "{}";
  if (verdict.result) {
    proto::RunResult parsed = *verdict.result;
    // The planned identity wins over what the child says, so resuming always finds the line.
    parsed.set_map(fileName(run.mapPath));
    parsed.set_scen(fileName(run.scenPath));
    parsed.set_agents(run.agents);
    parsed.set_algo(run.algo);
    if (parsed.version().empty()) parsed.set_version(CORCA_VERSION);
    base = io::toJson(parsed);
  } else {
    // Not a RunResult with zeros: a run that produced nothing must not look like a poor result.
    extra.add("version", std::string(CORCA_VERSION));
    extra.add("map", fileName(run.mapPath));
    extra.add("scen", fileName(run.scenPath));
    extra.add("agents", static_cast<double>(run.agents));
    extra.add("algo", run.algo);
    extra.add("runtime", runtime);
  }
  extra.add("instance", static_cast<double>(run.instance));
  extra.add("map_path", run.mapPath);
  extra.add("scen_path", run.scenPath);
  extra.add("sweep_status", std::string(outcomeName(verdict.outcome)));
  // Wall-clock timings of runs that shared the machine are not step times; this says how many did.
  extra.add("sweep_jobs", static_cast<double>(jobs));
  if (verdict.outcome != Outcome::kOk) {
    if (r.started && r.signal == 0) {
      extra.add("exit_code", static_cast<double>(r.exitCode));
    } else {
      extra.addNull("exit_code");
    }
    if (r.signal != 0) {
      extra.add("signal", static_cast<double>(r.signal));
    } else {
      extra.addNull("signal");
    }
    extra.add("stderr", validUtf8Tail(r.err, kStderrTail));
    if (!verdict.sweepError.empty()) extra.add("sweep_error", verdict.sweepError);
  }
  return extra.appendedTo(base);
}

}  // namespace corca::cli
