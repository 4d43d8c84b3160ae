// The in-process engine (paper, Algorithm 1's loop): synchronous steps in which every agent
// decides from the messages of the previous step, then all move p += v dt. Pure and
// deterministic; the caller owns the clock and times the steps.
#pragma once

#include <cstdint>
#include <memory>
#include <set>
#include <vector>

#include "common/engine/local_bus.h"
#include "common/engine/run_monitor.h"
#include "common/engine/static_world.h"
#include "common/map/scenario.h"
#include "common/plan/fleet_plan.h"
#include "common/policy/agent.h"

namespace corca {

// Told about every -MAPF solve as it happens, so that a caller can time solves without the core
// reading a clock.
class SolveObserver {
 public:
  virtual ~SolveObserver() = default;
  virtual void solveStarted(std::size_t agent) = 0;
  virtual void solveFinished(std::size_t agent) = 0;
};

// The -MAPF fallback's counts over a run (docs/fallback-protocol.md, metrics).
struct FallbackStats {
  std::int64_t calls = 0;   // solves, one per group, by its leader
  std::int64_t agents = 0;  // members summed over those solves
  std::int64_t failed = 0;  // solves that found no plan, plus groups whose deadline passed
};

class Simulation {
 public:
  Simulation(std::shared_ptr<const StaticWorld> world, const std::vector<AgentTask>& tasks,
             const FleetPlan& plan);

  void step();
  bool finished() const { return monitor_.finished(); }
  std::int64_t steps() const { return step_; }

  const StaticWorld& world() const { return *world_; }
  const RunMonitor& monitor() const { return monitor_; }
  const std::vector<Vec2>& positions() const { return positions_; }
  const std::vector<Vec2>& velocities() const { return velocities_; }
  const std::vector<Decision>& lastDecisions() const { return decisions_; }
  std::size_t agentCount() const { return agents_.size(); }
  const std::vector<Agent>& agents() const { return agents_; }
  FallbackStats fallbackStats() const;
  void setSolveObserver(SolveObserver* observer) { observer_ = observer; }

 private:
  AgentState stateOf(std::size_t i) const;

  std::shared_ptr<const StaticWorld> world_;
  std::vector<Agent> agents_;
  std::vector<Vec2> positions_;
  std::vector<Vec2> velocities_;
  std::vector<Decision> decisions_;
  LocalBus bus_;
  RunMonitor monitor_;
  std::int64_t step_ = 0;
  Inbox inbox_;
  SolveObserver* observer_ = nullptr;
  std::set<std::pair<std::int32_t, std::int64_t>> timedOutGroups_;
};

}  // namespace corca
