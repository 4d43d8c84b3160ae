// What a run record holds (io/proto/record.proto) and how frames are encoded, shared by the
// in-process engine (tools/corca) and the DDS sim host, so both write the same record for the
// same run.
#pragma once

#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "common/engine/run_monitor.h"
#include "common/map/scenario.h"
#include "common/plan/fleet_plan.h"
#include "common/protocol/corridor_token.h"
#include "common/protocol/messages.h"
#include "common/world/static_world.h"
#include "io/proto/record.pb.h"

namespace corca::io {

// One agent as a frame shows it: what it published after the step.
struct RecordedAgent {
  Vec2 position = Vec2::Zero();
  AgentMode mode = AgentMode::kOrca;
  Vec2 waypoint = Vec2::Zero();
  std::optional<CorridorToken> token;
  std::uint8_t fallbackPhase = 0;  // -MAPF variants: FallbackPhase
  std::int32_t fallbackGroup = -1;
};

proto::RecordHeader recordHeader(const std::string& map, const std::string& scen,
                                 const StaticWorld& world, const std::vector<AgentTask>& tasks,
                                 const FleetPlan& plan, int every);

// Encodes frames with waypoints and tokens only for the agents whose values changed.
class FrameEncoder {
 public:
  // Called after every step, recorded or not, so that a contact between two recorded frames
  // still shows in the next one.
  void noteContacts(const RunMonitor& monitor);
  // `fallback`: the algorithm has the -MAPF fallback, whose phases and groups every frame then
  // carries for every agent.
  proto::RecordFrame encode(std::int64_t step, const std::vector<RecordedAgent>& agents,
                            const RunMonitor& monitor, bool fallback);

 private:
  struct Snapshot {
    float x = 0, y = 0;
    int corridor = -1;
    std::int64_t claimStep = 0;
    int status = 0;
    int direction = 0;
    bool operator==(const Snapshot&) const = default;
  };
  std::vector<Snapshot> last_;
  bool first_ = true;
  std::set<int> contacts_;
};

}  // namespace corca::io
