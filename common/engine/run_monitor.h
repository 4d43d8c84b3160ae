// The referee of a run (paper, Experiment section): who has arrived and since when, contact
// episodes with agents and walls, and when to stop. The in-process engine and the DDS sim host
// both feed it the positions after every step, so they end runs identically.
#pragma once

#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "common/config/params.h"
#include "common/geometry/vec2.h"
#include "common/map/grid.h"
#include "common/orca/neighbour_grid.h"
#include "common/protocol/corridor_token.h"
#include "common/protocol/token_handshake.h"

namespace corca {

enum class StopReason {
  kRunning,
  kSolved,                 // every agent parked at its goal, no contact ever
  kArrivedWithCollisions,  // every agent parked, but some contact happened on the way
  kStalled,                // mean speed below stallSpeed over stallWindow steps
  kMaxSteps,               // step limit reached
};

const char* stopReasonName(StopReason r);

class RunMonitor {
 public:
  RunMonitor(const Grid& grid, const Params& params, std::vector<Vec2> goals);
  // Robots of different sizes (issue 21 item 3): each agent's true radius, by id. Two agents touch
  // closer than the sum of theirs, an agent and a wall closer than its own. Empty (the default):
  // every agent has params.radius. Before the first observe().
  void useRadii(std::vector<double> radii);

  // Positions and velocities after step `step` (1-based: the state after `step` moves).
  void observe(std::int64_t step, const std::vector<Vec2>& positions,
               const std::vector<Vec2>& velocities);

  // The corridor tokens the agents published with the decisions of the step just observed: a
  // corridor with agents inside in both directions is a breach of the token protocol's guarantee
  // (docs/corridor-tokens.md), counted once per corridor and step, from the first step on.
  // Under the handshake its tokens count too: a corridor with agents granted or inside in both
  // directions by `handshakes`, or inside by `tokens`, is one breach per step.
  void observeTokens(const std::vector<CorridorToken>& tokens,
                     const std::vector<HandshakeToken>& handshakes = {});
  // Corridor-steps with both directions inside (RunResult.corridor_conflicts; must be 0).
  std::int64_t corridorConflicts() const { return corridorConflicts_; }

  StopReason stopReason() const { return stop_; }
  bool finished() const { return stop_ != StopReason::kRunning; }
  std::int64_t stepsObserved() const { return lastStep_; }
  // Step from which the agent has stayed at its goal, or nullopt when it is not there now.
  const std::vector<std::optional<std::int64_t>>& arrivalSteps() const { return arrivalStep_; }
  std::int64_t agentCollisions() const { return agentCollisions_; }
  std::int64_t obstacleCollisions() const { return obstacleCollisions_; }
  const std::vector<bool>& atGoal() const { return atGoal_; }
  // Agents touching another agent or a wall after the last observed step, ascending: for run
  // records, so a replay can mark the contacts that the collision counts are made of.
  std::vector<int> agentsInContact() const;

 private:
  void countAgentContacts(const std::vector<Vec2>& positions);
  void countObstacleContacts(const std::vector<Vec2>& positions);

  const Grid& grid_;
  Params params_;
  std::vector<Vec2> goals_;
  std::vector<double> radii_;  // per agent; empty: params_.radius for all
  double largestRadius_ = 0.0;
  NeighbourGrid contacts_;
  std::vector<std::optional<std::int64_t>> arrivalStep_;
  std::vector<bool> atGoal_;
  std::vector<std::uint64_t> agentPairsInContact_;  // sorted keys of the previous step
  std::vector<std::uint64_t> cellContacts_;  // sorted (agent, cell) keys of the previous step
  std::vector<std::uint64_t> scratchKeys_;
  std::vector<int> scratchNear_;
  std::deque<double> speedWindow_;
  double speedWindowSum_ = 0.0;
  std::int64_t agentCollisions_ = 0;
  std::int64_t obstacleCollisions_ = 0;
  std::int64_t corridorConflicts_ = 0;
  std::vector<std::pair<std::int32_t, int>> scratchInside_;  // (corridor, direction bit)
  std::int64_t lastStep_ = 0;
  StopReason stop_ = StopReason::kRunning;
};

}  // namespace corca
