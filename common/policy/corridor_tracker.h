// CheckDependency, the paper's Algorithm 4: follows an agent through the corridor traversals of
// its plan, claims each corridor with tokens when approaching it, and says when the agent must
// wait (drift) because an opposite-direction agent holds the corridor or an earlier agent of its
// own direction is still entering it. The token rules themselves are in protocol/corridor_token.h.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "common/engine/static_world.h"
#include "common/orca/obstacle_segments.h"
#include "common/policy/agent_plan.h"
#include "common/protocol/claim_digest.h"
#include "common/protocol/corridor_token.h"
#include "common/protocol/messages.h"

namespace corca {

class CorridorTracker {
 public:
  CorridorTracker(std::int32_t agent, const AgentPlan& plan);

  struct Outcome {
    std::optional<CorridorToken> token;    // to publish this step
    bool wait = false;                     // hold back from the corridor (drift mode)
    std::optional<ObstacleSegment> mouth;  // while waiting: the corridor's mouth, as a wall
  };

  // `claims`: verdicts on the tokens delivered this step for corridorToHear() (null: none);
  // `neighbours`: states seen this step.
  Outcome update(const StaticWorld& world, std::int64_t step, const Vec2& position,
                 bool parkedAtGoal, const ClaimVerdicts* claims,
                 const std::vector<const AgentState*>& neighbours);

  // A restarted agent at `position`: progress is where its guidance path passes nearest, the
  // corridors behind that are done, and one it stands in is held ahead of every claim, as at
  // the start of a run.
  void resumeAt(const StaticWorld& world, const Vec2& position);

  // The corridor this agent deals with next (-1: none left).
  int corridorOfInterest() const;
  // The corridor whose tokens to deliver next step (-1: none). An agent that has not started
  // claiming never reads tokens, and most agents most of the time are in that phase.
  int corridorToHear() const { return phase_ == Phase::kIdle ? -1 : corridorOfInterest(); }
  // Granted a corridor it has not entered yet: the agent every waiting one holds back for.
  bool awaitingEntry() const { return phase_ == Phase::kClaiming && granted_; }
  // Every corridor this agent may ever claim, for subscriptions.
  std::vector<int> corridorsUsed() const;
  const Traversal* current() const {
    return next_ < traversals_.size() ? &traversals_[next_] : nullptr;
  }

 private:
  enum class Phase { kIdle, kClaiming, kInside };

  bool approaching(const StaticWorld& world, const Vec2& position,
                   const std::vector<const AgentState*>& neighbours) const;
  // Within corridor_approach of the corridor's first cell.
  bool atCorridor(const StaticWorld& world, const Vec2& position) const;
  // Steps until the agent could be at the corridor: 0 when it is; a claim is dated step + this.
  std::int64_t stepsToArrive(const StaticWorld& world, const Vec2& position) const;
  double distanceToEntry(const StaticWorld& world, const Vec2& position) const;
  CorridorToken token(TokenStatus status) const;
  void finishTraversal();
  void trackProgress(Cell cell);
  std::optional<ObstacleSegment> mouth(const Grid& grid) const;

  std::int32_t agent_;
  std::vector<Traversal> traversals_;
  std::vector<Cell> entryCells_;                 // first corridor cell of each traversal
  std::vector<std::optional<Cell>> entrySides_;  // outside cell it enters through
  std::vector<std::optional<Cell>> exitSides_;   // outside cell it leaves to
  std::vector<Cell> guidance_;
  std::size_t progress_ = 0;  // furthest guidance cell the agent has stood on, in a short window
  Cell progressCell_{-1, -1};
  std::size_t next_ = 0;
  Phase phase_ = Phase::kIdle;
  std::int64_t claimStep_ = 0;
  bool granted_ = false;
  // A granted agent that has not got kGrantProgress m nearer the corridor for
  // kGrantPatienceSteps gives the grant up.
  static constexpr double kGrantProgress = 0.5;
  static constexpr std::int64_t kGrantPatienceSteps = 100;
  double grantBest_ = 0.0;
  std::int64_t grantProgressStep_ = 0;
};

}  // namespace corca
