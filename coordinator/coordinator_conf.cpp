#include "coordinator/coordinator_conf.h"

#include "io/proto/deploy.pb.h"

namespace corca::coordinator {

std::optional<int> parseCoordinatorCommandLine(CLI::App& app, int argc, char** argv,
                                               const dds::ConfFlags& flags) {
  proto::CoordinatorConf conf;
  // The coordinator makes the plan, but from a config file or a plan file, as `corca run` does:
  // one place for the run's parameters, echoed into the result.
  const std::string why = "is a run parameter: set it in the config file (config: FILE)";
  const dds::ConfRules rules{
      "corca-coordinator", &conf, {{"radius", why}, {"max_speed", why}, {"speed", why}}, {}};
  return dds::parseWithConf(app, argc, argv, flags, rules);
}

}  // namespace corca::coordinator
