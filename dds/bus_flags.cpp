#include "dds/bus_flags.h"

#include <CLI/CLI.hpp>
#include <sstream>

namespace corca::dds {

void addProcessFlags(CLI::App& app, ProcessFlags& flags) {
  app.add_option("--domain", flags.bus.domain, "DDS domain id; runs on different ids never meet")
      ->check(CLI::Range(0, 232));
  app.add_option("--transport", flags.bus.transport,
                 "udp (127.0.0.1 only), shm (shared memory, UDP on 127.0.0.1 for discovery), or "
                 "profile (the default participant of --dds-profile)")
      ->check(CLI::IsMember({"udp", "shm", "profile"}));
  app.add_option("--dds-profile", flags.bus.profileFile,
                 "Fast DDS XML profile file for --transport profile (see deploy/)")
      ->check(CLI::ExistingFile);
  app.add_option("--lease-s", flags.bus.leaseSeconds,
                 "Seconds without news after which a peer process counts as lost")
      ->check(CLI::Range(0.2, 600.0));
  app.add_option("--wait-s", flags.waitSeconds,
                 "Seconds to wait for the coordinator, the other processes, or a step")
      ->check(CLI::Range(0.1, 3600.0));
  app.add_option("--log-level", flags.logLevel, "trace, debug, info, warn, error")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "off"}));
}

std::vector<std::string> processArgs(const ProcessFlags& flags) {
  const auto text = [](double v) {
    std::ostringstream s;
    s << v;
    return s.str();
  };
  std::vector<std::string> args = {"--domain",    std::to_string(flags.bus.domain),
                                   "--transport", flags.bus.transport,
                                   "--lease-s",   text(flags.bus.leaseSeconds),
                                   "--wait-s",    text(flags.waitSeconds),
                                   "--log-level", flags.logLevel};
  if (!flags.bus.profileFile.empty()) {
    args.push_back("--dds-profile");
    args.push_back(flags.bus.profileFile);
  }
  return args;
}

}  // namespace corca::dds
