#include "agent/agent_conf.h"

#include "io/proto/deploy.pb.h"

namespace corca::agent {

std::optional<int> parseAgentCommandLine(CLI::App& app, int argc, char** argv,
                                         const AgentOptions& options, const dds::ConfFlags& flags) {
  proto::AgentConf conf;
  const std::string why =
      "is the plan's, which is authoritative (the coordinator's setup carries it): remove it "
      "from the conf";
  const dds::ConfRules rules{
      "corca-agent",
      &conf,
      {{"radius", why}, {"max_speed", why}, {"speed", why}},
      [&](const dds::ConfFile& file) { dds::checkRobotConf(file, options.robot); }};
  return dds::parseWithConf(app, argc, argv, flags, rules);
}

}  // namespace corca::agent
