// A contiguous block of agents stepped together (paper, Algorithm 1 lines 4-10 for each agent of
// the block): the whole fleet inside the in-process engine, or the agents one DDS agent process
// hosts. Both step their agents through this one class, so a distributed run decides and moves
// exactly as the in-process engine does.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "common/engine/local_bus.h"
#include "common/engine/static_world.h"
#include "common/map/scenario.h"
#include "common/plan/fleet_plan.h"
#include "common/policy/agent.h"

namespace corca {

class AgentBlock {
 public:
  // Hosts agents first .. first + count - 1 of `tasks` (the whole fleet's tasks and plan).
  AgentBlock(std::shared_ptr<const StaticWorld> world, const std::vector<AgentTask>& tasks,
             const FleetPlan& plan, std::int32_t first, std::int32_t count);

  // Decides every hosted agent from what `bus` delivers for `step` (the states and tokens
  // published after step `step`), then moves them all: p += v dt.
  void step(std::int64_t step, LocalBus& bus);

  // What the block publishes after `step` (0: the initial states, before any move).
  std::vector<AgentState> states(std::int64_t step) const;
  std::vector<CorridorToken> tokens() const;
  void publishTo(LocalBus& bus, std::int64_t step) const;

  std::int32_t first() const { return first_; }
  std::size_t size() const { return agents_.size(); }
  bool hosts(std::int32_t id) const {
    return id >= first_ && id < first_ + static_cast<std::int32_t>(agents_.size());
  }
  const std::vector<Vec2>& positions() const { return positions_; }
  const std::vector<Vec2>& velocities() const { return velocities_; }
  const std::vector<Decision>& lastDecisions() const { return decisions_; }

 private:
  AgentState stateOf(std::size_t local, std::int64_t step) const;

  std::shared_ptr<const StaticWorld> world_;
  std::int32_t first_;
  std::vector<Agent> agents_;
  std::vector<Vec2> positions_;
  std::vector<Vec2> velocities_;
  std::vector<Decision> decisions_;
  Inbox inbox_;
};

}  // namespace corca
