#include "dds/fleet_setup.h"

#include <cstdio>

#include "common/map/input_error.h"
#include "common/map/movingai.h"
#include "io/config_io.h"
#include "io/plan_io.h"

namespace corca::dds {
namespace {

// Names a run by its content: processes started for another instance on the same domain
// see a different id and refuse it.
std::string contentId(const std::string& a, const std::string& b) {
  std::uint64_t h = 1469598103934665603ULL;
  for (const std::string* s : {&a, &b})
    for (unsigned char c : *s) h = (h ^ c) * 1099511628211ULL;
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h));
  return text;
}

}  // namespace

idl::FleetSetup encodeSetup(const std::string& mapName, const std::string& scenName,
                            const std::string& mapText, const proto::PlanFile& plan) {
  const std::string bytes = plan.SerializeAsString();
  idl::FleetSetup s;
  s.run_id(contentId(mapText, bytes));
  s.map_name(mapName);
  s.scen_name(scenName);
  s.map_text(mapText);
  s.plan(std::vector<std::uint8_t>(bytes.begin(), bytes.end()));
  s.agents(plan.agents_size());
  return s;
}

Fleet decodeSetup(const idl::FleetSetup& setup, const std::string& source) {
  Fleet f;
  f.runId = setup.run_id();
  f.mapName = setup.map_name();
  f.scenName = setup.scen_name();
  const auto& bytes = setup.plan();
  if (!f.planFile.ParseFromArray(bytes.data(), static_cast<int>(bytes.size())))
    throw InputError(source, 0, "the plan does not decode");
  if (f.planFile.agents_size() != setup.agents())
    throw InputError(source, 0,
                     "the plan has " + std::to_string(f.planFile.agents_size()) +
                         " agents, the setup says " + std::to_string(setup.agents()));
  const Params params = io::applyConfig(f.planFile.config(), Params{}, source);
  Grid grid = parseMovingAiMap(setup.map_text(), f.mapName, params.cellSize);
  for (const auto& a : f.planFile.agents()) {
    AgentTask t;
    t.start = Vec2(a.start_x(), a.start_y());
    t.goal = Vec2(a.goal_x(), a.goal_y());
    // The plan's bodies are every process's (fromPlanFile checks them).
    if (a.has_radius()) t.radius = a.radius();
    if (a.has_max_speed()) t.maxSpeed = a.max_speed();
    f.tasks.push_back(t);
  }
  f.plan = io::fromPlanFile(f.planFile, source, grid, f.tasks, f.mapName);
  f.world = std::make_shared<const StaticWorld>(std::move(grid), params);
  return f;
}

}  // namespace corca::dds

#include <chrono>
#include <stdexcept>

#include "dds/take.h"

namespace corca::dds {

Fleet awaitSetup(eprosima::fastdds::dds::DataReader* reader, Wakeup& wakeup, int domain,
                 double seconds, const std::atomic<bool>& stop) {
  return decodeSetup(awaitSetupSample(reader, wakeup, domain, seconds, stop));
}

idl::FleetSetup awaitSetupSample(eprosima::fastdds::dds::DataReader* reader, Wakeup& wakeup,
                                 int domain, double seconds, const std::atomic<bool>& stop) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  std::uint64_t seen = wakeup.count();
  while (!stop) {
    auto samples = takeAll<idl::FleetSetup>(reader);
    if (!samples.empty()) return samples.back().first;
    if (std::chrono::steady_clock::now() > deadline) {
      throw std::runtime_error("no coordinator published a setup on DDS domain " +
                               std::to_string(domain) + " within " + std::to_string(seconds) +
                               " s (is corca-coordinator running with the same --domain? It "
                               "leaves once every agent of its run has acknowledged the setup)");
    }
    seen = wakeup.waitAfter(seen, std::chrono::milliseconds(100));
  }
  throw std::runtime_error("interrupted while waiting for the coordinator");
}

}  // namespace corca::dds
