#include "io/result_io.h"

#include <google/protobuf/util/json_util.h>

#include <algorithm>
#include <stdexcept>

#include "io/config_io.h"

namespace corca::io {

proto::RunResult makeResult(const RunIdentity& identity, const Params& params,
                            const RunMonitor& monitor) {
  proto::RunResult r;
  r.set_version(CORCA_VERSION);
  r.set_map(identity.map);
  r.set_scen(identity.scen);
  r.set_runtime(identity.runtime);
  r.set_agents(static_cast<std::int32_t>(monitor.arrivalSteps().size()));
  r.set_algo(algorithmName(params.algorithm));
  *r.mutable_config() = toProto(params);
  r.set_success(monitor.stopReason() == StopReason::kSolved);
  r.set_stop_reason(stopReasonName(monitor.stopReason()));
  r.set_steps(static_cast<std::int32_t>(monitor.stepsObserved()));

  double flowtime = 0.0;
  double lastArrival = 0.0;
  int arrived = 0;
  for (const auto& step : monitor.arrivalSteps()) {
    auto* value = r.mutable_arrivals()->add_values();
    if (step) {
      const double seconds = static_cast<double>(*step) * params.dt;
      value->set_number_value(seconds);
      flowtime += seconds;
      lastArrival = std::max(lastArrival, seconds);
      ++arrived;
    } else {
      value->set_null_value(google::protobuf::NULL_VALUE);
    }
  }
  const bool allArrived = arrived == r.agents();
  r.set_arrived(arrived);
  r.set_flowtime(flowtime);
  r.set_flowtime_partial(!allArrived);
  r.set_makespan(allArrived ? lastArrival
                            : static_cast<double>(monitor.stepsObserved()) * params.dt);
  r.set_collisions_agent(static_cast<std::int32_t>(monitor.agentCollisions()));
  r.set_collisions_obstacle(static_cast<std::int32_t>(monitor.obstacleCollisions()));
  r.set_corridor_conflicts(static_cast<std::int32_t>(monitor.corridorConflicts()));
  return r;
}

std::string toJson(const google::protobuf::Message& message) {
  google::protobuf::util::JsonPrintOptions options;
  options.always_print_primitive_fields = true;
  options.preserve_proto_field_names = true;
  std::string json;
  if (!google::protobuf::util::MessageToJsonString(message, &json, options).ok()) {
    throw std::runtime_error("cannot convert result to JSON");
  }
  return json;
}

}  // namespace corca::io
