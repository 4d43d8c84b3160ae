// A contiguous block of agents stepped together (paper, Algorithm 1 lines 4-10 for each agent of
// the block): the whole fleet inside the in-process engine, or the agents one DDS agent process
// hosts. Both step their agents through this one class, so a distributed run decides and moves
// exactly as the in-process engine does.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <set>
#include <utility>
#include <vector>

#include "common/engine/local_bus.h"
#include "common/map/scenario.h"
#include "common/plan/fleet_plan.h"
#include "common/policy/agent.h"
#include "common/world/static_world.h"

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

class AgentBlock {
 public:
  // Hosts agents first .. first + count - 1 of `tasks` (the whole fleet's tasks and plan).
  AgentBlock(std::shared_ptr<const StaticWorld> world, const std::vector<AgentTask>& tasks,
             const FleetPlan& plan, std::int32_t first, std::int32_t count);

  // Decides every hosted agent from what `bus` delivers for `step` (the states and tokens
  // published after step `step`), then moves them all: p += v dt.
  void step(std::int64_t step, LocalBus& bus);

  // The same in parts, for agents whose bodies move by themselves (the wall-clock loop on a
  // robot, docs/realtime.md): sense() sets where an agent is now, decide() decides every hosted
  // agent without moving it, command() records what each body was told to do (the velocities
  // its state publishes).
  void sense(std::size_t local, const Vec2& position);
  void decide(std::int64_t step, LocalBus& bus);
  void command(const std::vector<Vec2>& velocities);
  // The velocities agent `local`'s base can follow in its next decision (hard half-planes for
  // its ORCA); none for a holonomic base.
  void limitVelocities(std::size_t local, std::vector<HalfPlane> trackable);

  // Every hosted agent runs the corridor handshake instead of the step rule, its groups taken
  // from `plan` (every agent whose traversals cross a corridor, as FleetPlan::dependencyGroups). Lock-step blocks do so from the constructor when
  // the parameters ask for it; a wall-clock runtime calls it for its clock's default. Before the
  // first step only; nothing for algorithms without corridor dependencies.
  void useHandshakes(const FleetPlan& plan);
  bool handshaking() const { return handshaking_; }
  // After resume(): the hosted agents' handshakes start afresh as incarnation `incarnation`
  // (token_handshake.h, startIncarnation), above every version their earlier run published.
  void restartHandshakes(std::uint32_t incarnation);
  // The run's loss verdict on agent `id` (its process lost, its robot stopped), for every hosted
  // agent's handshakes; nothing under the step rule.
  void memberLost(std::int32_t id);

  // A restarted process takes its agents back where the rest of the fleet last saw them
  // (`fleetPositions`, indexed by agent id), standing still, each on its route leg nearest to
  // there. Their memory (tokens, drift, fallback) starts afresh, as at the start of a run.
  void resume(const std::vector<Vec2>& fleetPositions);

  // What the block publishes after `step` (0: the initial states, before any move).
  std::vector<AgentState> states(std::int64_t step) const;
  std::vector<CorridorToken> tokens() const;
  // The handshake tokens the hosted agents published with their last decisions (none under the
  // step rule), ascending by agent then corridor.
  const std::vector<HandshakeToken>& handshakeTokens() const { return handshakeOut_; }
  // Moves the fallback messages of the last decisions into the bus.
  void publishTo(LocalBus& bus, std::int64_t step);

  std::int32_t first() const { return first_; }
  std::size_t size() const { return agents_.size(); }
  bool hosts(std::int32_t id) const {
    return id >= first_ && id < first_ + static_cast<std::int32_t>(agents_.size());
  }
  const std::vector<Vec2>& positions() const { return positions_; }
  const std::vector<Vec2>& velocities() const { return velocities_; }
  const std::vector<Decision>& lastDecisions() const { return decisions_; }
  const std::vector<Agent>& agents() const { return agents_; }
  // Solves by this block's leaders; groups whose deadline passed, each counted once (by key).
  FallbackStats fallbackStats() const;
  const std::set<std::pair<std::int32_t, std::int64_t>>& timedOutGroups() const {
    return timedOutGroups_;
  }
  void setSolveObserver(SolveObserver* observer) { observer_ = observer; }

 private:
  AgentState stateOf(std::size_t local, std::int64_t step) const;

  std::shared_ptr<const StaticWorld> world_;
  std::int32_t first_;
  std::vector<Agent> agents_;
  std::vector<Vec2> positions_;
  std::vector<Vec2> velocities_;
  std::vector<Decision> decisions_;
  std::vector<std::vector<HalfPlane>> trackable_;  // per agent; empty: holonomic
  Inbox inbox_;
  bool handshaking_ = false;
  std::vector<std::array<std::vector<int>, 2>> groups_;  // the plan's, under the handshake
  std::vector<HandshakeToken> handshakeOut_;
  std::vector<const HandshakeToken*> handshakeIn_;  // scratch
  SolveObserver* observer_ = nullptr;
  std::set<std::pair<std::int32_t, std::int64_t>> timedOutGroups_;
};

}  // namespace corca
