// The coordinator's one-shot hand-out (topic "corca/setup"): the map's text and the plan file
// (run configuration, every agent's start, goal and plan), exactly what `corca plan` writes.
// Every process rebuilds the same StaticWorld and FleetPlan from it, so they all decide on the
// same inputs as the in-process engine.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "common/map/scenario.h"
#include "common/plan/fleet_plan.h"
#include "common/world/static_world.h"
#include "idl/corca_messages.h"
#include "io/proto/plan.pb.h"

namespace corca::dds {

struct Fleet {
  std::string runId;
  std::string mapName;
  std::string scenName;
  std::shared_ptr<const StaticWorld> world;
  std::vector<AgentTask> tasks;
  FleetPlan plan;
  proto::PlanFile planFile;
};

idl::FleetSetup encodeSetup(const std::string& mapName, const std::string& scenName,
                            const std::string& mapText, const proto::PlanFile& plan);

// Throws InputError naming `source` when the setup does not decode or is inconsistent.
Fleet decodeSetup(const idl::FleetSetup& setup,
                  const std::string& source = "setup from the coordinator");

}  // namespace corca::dds

#include <atomic>

#include "dds/participant.h"

namespace corca::dds {

// Waits for the coordinator's setup sample on `reader` (woken through `wakeup`). Throws
// std::runtime_error naming the domain when none comes within `seconds` or `stop` is set.
idl::FleetSetup awaitSetupSample(eprosima::fastdds::dds::DataReader* reader, Wakeup& wakeup,
                                 int domain, double seconds, const std::atomic<bool>& stop);
// The same, decoded.
Fleet awaitSetup(eprosima::fastdds::dds::DataReader* reader, Wakeup& wakeup, int domain,
                 double seconds, const std::atomic<bool>& stop);

}  // namespace corca::dds
