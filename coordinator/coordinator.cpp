#include "coordinator/coordinator.h"

#include <spdlog/spdlog.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "common/map/input_error.h"
#include "dds/fleet_setup.h"
#include "dds/ready_roster.h"
#include "dds/security.h"
#include "dds/take.h"
#include "io/instance.h"
#include "io/plan_io.h"
#include "io/process/exit_codes.h"

namespace corca::coordinator {
namespace {

using Clock = std::chrono::steady_clock;

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "cannot read file");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

int runCoordinator(const CoordinatorOptions& options, const std::atomic<bool>& stop) {
  const Params params = options.params.resolve();
  const io::Instance instance = options.instance.load(params);
  std::optional<io::SavedPlan> saved;
  if (!options.planPath.empty())
    saved = io::SavedPlan{options.planPath, io::readPlanFile(options.planPath)};
  const auto planStart = Clock::now();
  const StaticWorld world(instance.grid, params);
  const FleetPlan plan = io::planInstance(world, instance, saved ? &*saved : nullptr);
  const double planSeconds = std::chrono::duration<double>(Clock::now() - planStart).count();
  const std::string mapName = io::baseName(instance.mapPath);
  const std::string scenName = io::baseName(instance.scenPath);
  const idl::FleetSetup setup = dds::encodeSetup(
      mapName, scenName, readText(instance.mapPath),
      io::toPlanFile(plan, params, instance.grid, instance.scenario.agents, mapName, scenName));
  spdlog::info("planned {} agents in {:.3f} s; run {}", plan.agents.size(), planSeconds,
               setup.run_id());

  dds::BusOptions bus = options.process.bus;
  bus.name = "corca-coordinator";
  dds::Participant participant(bus);
  dds::Wakeup wakeup;
  auto* readyReader = participant.reader(dds::TopicKind::kReady, wakeup);
  auto* setupWriter = participant.writer(dds::TopicKind::kSetup);
  if (!setupWriter->write(const_cast<idl::FleetSetup*>(&setup)))
    throw std::runtime_error("cannot publish the setup");

  dds::ReadyRoster roster(plan.agents.size(), setup.run_id());
  dds::SenderCheck senders(bus);  // with --security: notes only from their block's certificate
  const auto deadline = Clock::now() + std::chrono::duration<double>(options.process.waitSeconds);
  std::uint64_t seen = wakeup.count();
  while (!(roster.agentsComplete() && roster.simHostSeen())) {
    if (stop) return kExitInterrupted;
    for (auto& [note, info] : dds::takeAll<idl::Ready>(readyReader))
      if (senders.speaksFor(dds::writerPrefix(info), note.first_agent(), note.agent_count()))
        roster.add(note, dds::writerPrefix(info));
    if (roster.agentsComplete() && roster.simHostSeen()) break;
    if (Clock::now() > deadline) {
      std::string missing = roster.agentsComplete() ? "" : dds::idList(roster.missing());
      if (!roster.simHostSeen())
        missing += std::string(missing.empty() ? "" : " and ") + "the sim host";
      throw std::runtime_error(missing + " did not acknowledge the setup within " +
                               std::to_string(static_cast<int>(options.process.waitSeconds)) +
                               " s on DDS domain " + std::to_string(bus.domain));
    }
    seen = wakeup.waitAfter(seen, std::chrono::milliseconds(50));
  }
  setupWriter->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(5, 0));
  spdlog::info("setup acknowledged by {} agents in {} processes and the sim host",
               plan.agents.size(), roster.blocks().size());
  return kExitOk;
}

}  // namespace corca::coordinator
