#include "dds/setup_cache.h"

#include <spdlog/spdlog.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "common/map/input_error.h"
#include "io/input_file.h"
#include "io/proto/setup.pb.h"

namespace corca::dds {

void saveSetup(const std::string& path, const idl::FleetSetup& setup) {
  proto::SetupCache cache;
  cache.set_version(CORCA_VERSION);
  cache.set_run_id(setup.run_id());
  cache.set_map_name(setup.map_name());
  cache.set_scen_name(setup.scen_name());
  cache.set_map_text(setup.map_text());
  cache.set_plan(std::string(setup.plan().begin(), setup.plan().end()));
  cache.set_agents(setup.agents());
  const std::string temporary = path + ".partial";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out || !cache.SerializeToOstream(&out) || !out.flush())
      throw std::runtime_error(path + ": cannot write the setup cache");
  }
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) throw std::runtime_error(path + ": cannot write the setup cache: " + error.message());
}

std::optional<idl::FleetSetup> loadSetup(const std::string& path) {
  std::error_code error;
  if (!std::filesystem::exists(path, error)) return std::nullopt;
  // Bounded, regular files only (io/input_file.h): a FIFO or device here must not hang the agent.
  const std::string bytes = io::readInputFile(path);
  proto::SetupCache cache;
  if (!cache.ParseFromString(bytes) || cache.run_id().empty() || cache.plan().empty())
    throw InputError(path, 0,
                     "not a corca setup cache (written by corca-agent --setup-cache); remove it "
                     "to wait for the coordinator instead");
  idl::FleetSetup setup;
  setup.run_id(cache.run_id());
  setup.map_name(cache.map_name());
  setup.scen_name(cache.scen_name());
  setup.map_text(cache.map_text());
  setup.plan(std::vector<std::uint8_t>(cache.plan().begin(), cache.plan().end()));
  setup.agents(cache.agents());
  return setup;
}

}  // namespace corca::dds

namespace corca::dds {

Fleet obtainFleet(eprosima::fastdds::dds::DataReader* reader, Wakeup& wakeup,
                  const ProcessFlags& flags, const std::string& cache,
                  const std::atomic<bool>& stop, const std::string& who) {
  if (!cache.empty()) {
    if (std::optional<idl::FleetSetup> kept = loadSetup(cache)) {
      Fleet fleet = decodeSetup(*kept, cache);
      spdlog::info("{}: setup of run {} from {}", who, fleet.runId, cache);
      return fleet;
    }
  }
  const idl::FleetSetup setup =
      awaitSetupSample(reader, wakeup, flags.bus.domain, flags.waitSeconds, stop);
  Fleet fleet = decodeSetup(setup);
  if (!cache.empty()) saveSetup(cache, setup);
  return fleet;
}

}  // namespace corca::dds
