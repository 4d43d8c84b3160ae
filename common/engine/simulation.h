// The in-process engine (paper, Algorithm 1's loop): synchronous steps in which every agent
// decides from the messages of the previous step, then all move p += v dt. Pure and
// deterministic; the caller owns the clock and times the steps. The DDS runtime runs the same
// AgentBlock per process and the same RunMonitor in the sim host.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "common/engine/agent_block.h"
#include "common/engine/local_bus.h"
#include "common/engine/run_monitor.h"
#include "common/map/scenario.h"
#include "common/plan/fleet_plan.h"
#include "common/world/static_world.h"

namespace corca {

class Simulation {
 public:
  Simulation(std::shared_ptr<const StaticWorld> world, const std::vector<AgentTask>& tasks,
             const FleetPlan& plan);

  // Agent-to-agent messages suffer `spec` from the first step on (faulty_delivery.h); no faults
  // leave the run as it is. Before the first step().
  void setFaults(const faults::FaultSpec& spec) {
    bus_.setFaults(spec, world_->params.dt, fastest_);
  }
  void step();
  bool finished() const { return monitor_.finished(); }
  std::int64_t steps() const { return step_; }

  const StaticWorld& world() const { return *world_; }
  const RunMonitor& monitor() const { return monitor_; }
  const std::vector<Vec2>& positions() const { return fleet_.positions(); }
  const std::vector<Vec2>& velocities() const { return fleet_.velocities(); }
  const std::vector<Decision>& lastDecisions() const { return fleet_.lastDecisions(); }
  std::size_t agentCount() const { return fleet_.size(); }
  const std::vector<Agent>& agents() const { return fleet_.agents(); }
  FallbackStats fallbackStats() const { return fleet_.fallbackStats(); }
  void setSolveObserver(SolveObserver* observer) { fleet_.setSolveObserver(observer); }

 private:
  std::shared_ptr<const StaticWorld> world_;
  AgentBlock fleet_;
  LocalBus bus_;
  RunMonitor monitor_;
  double fastest_;  // the fleet's fastest maximum speed: how far a state may age
  std::int64_t step_ = 0;
};

}  // namespace corca
