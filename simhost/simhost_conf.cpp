#include "simhost/simhost_conf.h"

#include "io/proto/deploy.pb.h"

namespace corca::simhost {

std::optional<int> parseSimHostCommandLine(CLI::App& app, int argc, char** argv,
                                           const dds::ConfFlags& flags,
                                           const dds::RobotFlags& robot) {
  proto::SimHostConf conf;
  const std::string why =
      "is the plan's, which is authoritative (the coordinator's setup carries it): remove it "
      "from the conf";
  const dds::ConfRules rules{"corca-simhost",
                             &conf,
                             {{"radius", why}, {"max_speed", why}, {"speed", why}},
                             [&](const dds::ConfFile& file) { dds::checkRobotConf(file, robot); }};
  return dds::parseWithConf(app, argc, argv, flags, rules);
}

}  // namespace corca::simhost
