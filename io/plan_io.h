// Plan files: a FleetPlan and the instance it belongs to, as a binary Protobuf PlanFile.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "common/config/params.h"
#include "common/map/grid.h"
#include "common/map/scenario.h"
#include "common/plan/fleet_plan.h"
#include "io/proto/plan.pb.h"

namespace corca::io {

proto::GuidanceSummary toProto(const GuidanceSummary& guidance);

proto::PlanFile toPlanFile(const FleetPlan& plan, const Params& params, const Grid& grid,
                           const std::vector<AgentTask>& tasks, const std::string& map,
                           const std::string& scen);

// FNV-1a over the map's width, height and blocked cells: what a plan names its map by, beside the
// name and size (never 0).
std::uint64_t mapDigest(const Grid& grid);

void writePlanFile(const std::string& path, const proto::PlanFile& plan);
proto::PlanFile readPlanFile(const std::string& path);

// Checks that the plan fits this instance (map name, size and cells, agent count, starts and
// goals) and that it holds together (waypoints finite and on the map, guidance cells free and
// each a step from the last, traversals inside the guidance path, on a corridor of this map that
// holds those cells, direction 0 or 1), and converts it. Throws InputError naming the plan file,
// the agent and what does not fit.
FleetPlan fromPlanFile(const proto::PlanFile& file, const std::string& path, const Grid& grid,
                       const std::vector<AgentTask>& tasks, const std::string& map);

}  // namespace corca::io
