// CheckDependency, the paper's Algorithm 4: follows an agent through the corridor traversals of
// its plan, claims each corridor with tokens when approaching it, and says when the agent must
// wait (drift) because an opposite-direction agent holds the corridor or an earlier agent of its
// own direction is still entering it. Parked at a goal inside a corridor, it publishes a parked
// token and clears out for claims that must pass it. The token rules themselves are in
// protocol/corridor_token.h.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "common/orca/obstacle_segments.h"
#include "common/plan/agent_plan.h"
#include "common/protocol/agent_handshakes.h"
#include "common/protocol/claim_digest.h"
#include "common/protocol/corridor_token.h"
#include "common/protocol/messages.h"
#include "common/world/static_world.h"

namespace corca {

class CorridorTracker {
 public:
  CorridorTracker(std::int32_t agent, const AgentPlan& plan);

  struct Outcome {
    std::optional<CorridorToken> token;    // to publish this step
    bool wait = false;                     // hold back from the corridor (drift mode)
    std::optional<ObstacleSegment> mouth;  // while waiting: the corridor's mouth, as a wall
    std::optional<Vec2> target;            // clearing out of its goal's corridor: head here
  };

  // `claims`: verdicts on the tokens delivered this step for corridorToHear() (null: none);
  // `neighbours`: states seen this step.
  Outcome update(const StaticWorld& world, std::int64_t step, const Vec2& position,
                 bool parkedAtGoal, const ClaimVerdicts* claims,
                 const std::vector<const AgentState*>& neighbours);

  // Under the handshake (token_protocol handshake, docs/corridor-tokens.md, "How the tracker
  // drives the handshake"): the agent's corridor handshakes, built from the plan's groups, which
  // update() drives from then on (claim, grant, entered, release, leave) instead of asking
  // ClaimVerdicts for the other direction; its runtime feeds them tokens and publishes theirs.
  // Before the first update(): an agent that starts inside holds its corridor from the start.
  void useHandshakes(AgentHandshakes handshakes);
  // A restarted agent's handshakes, a new incarnation's (AgentHandshakes::startIncarnation),
  // after resumeAt(): nothing is held from the start; a corridor it stands in it claims.
  void restartHandshakes(AgentHandshakes handshakes) { handshakes_ = std::move(handshakes); }
  AgentHandshakes* handshakes() { return handshakes_ ? &*handshakes_ : nullptr; }
  const AgentHandshakes* handshakes() const { return handshakes_ ? &*handshakes_ : nullptr; }

  // A restarted agent at `position`: progress is where its guidance path passes nearest, the
  // corridors behind that are done, and one it stands in is held ahead of every claim, as at
  // the start of a run.
  void resumeAt(const StaticWorld& world, const Vec2& position);

  // The corridor this agent deals with next (-1: none left).
  int corridorOfInterest() const;
  // Whether update() may still have something to say, the agent standing in `cell`: a corridor
  // of its plan ahead, its goal inside one (which it holds with a parked token once there), or
  // the cell it entered the corridor it passed last by (pushed back through it).
  bool hasWork(Cell cell) const {
    return next_ < legs_.size() || !prepared_ || goalCorridor_ >= 0 ||
           (next_ > 0 && legs_[next_ - 1].entrySide == cell);
  }
  // The corridor whose tokens to deliver next step (-1: none). An agent that has not started
  // claiming never reads tokens, and most agents most of the time are in that phase.
  int corridorToHear() const {
    if (next_ >= legs_.size()) return holding_ ? goalCorridor_ : -1;
    return phase_ == Phase::kIdle ? -1 : corridorOfInterest();
  }
  // Granted a corridor it has not entered yet: the agent every waiting one holds back for.
  bool awaitingEntry() const { return phase_ == Phase::kClaiming && granted_; }
  // The corridor it passed last on its way, from outside to outside, and by which cells.
  struct Passage {
    int corridor = -1;
    Cell entrySide;
    Cell exitSide;
  };
  std::optional<Passage> lastPassed() const {
    if (next_ == 0) return std::nullopt;
    const Leg& last = legs_[next_ - 1];
    if ((last.kind != Kind::kPlan && last.kind != Kind::kRetrace) || !last.entrySide ||
        !last.exitSide || *last.entrySide == *last.exitSide)
      return std::nullopt;
    return Passage{last.traversal.corridor, *last.entrySide, *last.exitSide};
  }
  // Every corridor this agent may ever claim, for subscriptions.
  std::vector<int> corridorsUsed() const;
  const Traversal* current() const {
    return next_ < legs_.size() ? &legs_[next_].traversal : nullptr;
  }

 public:
  // An agent whose maximum speed is not the run's (issue 21 item 3): its time to reach a corridor
  // is counted at its own speed.
  void setMaxSpeed(double maxSpeed) { maxSpeed_ = maxSpeed; }

 private:
  // kDeferring: back out of its goal's corridor after clearing it, holding back without a claim
  // while the claim it cleared the way for (or any other in the way of its goal) is outside.
  enum class Phase { kIdle, kDeferring, kClaiming, kInside };
  // Traversals of the plan, and the two an agent whose goal is inside a corridor adds when it
  // must let a claim past: out through the claimant's end, then back in to its goal.
  // kRetrace: pushed back out through the end it entered a corridor of its plan by, after it had
  // passed it (tokenless, swept along by the other direction's stream), the agent passes it again
  // by a claim like any other; without one it would press head-on into that stream at the mouth.
  enum class Kind { kPlan, kClearing, kReentry, kRetrace };

  // One traversal leg, the plan's or one the tracker added, with everything the state machine
  // reads of it. The invariants live here: a leg's entry cell is the corridor's cell it steps in
  // first; entrySide is the outside cell just before it, exitSide the one just after the leg's
  // last cell (none where the leg starts or ends inside the corridor); an added leg lies on no
  // cell of the guidance path (see added()), so progress along that path never finishes it.
  struct Leg {
    Kind kind = Kind::kPlan;
    Traversal traversal;
    Cell entryCell;
    std::optional<Cell> entrySide;
    std::optional<Cell> exitSide;
    // CorridorToken::reach; for the plan's legs it needs the map and is set by prepare().
    std::int32_t reach = -1;

    // The plan's traversal `t`, its cells read off the guidance path.
    static Leg planned(const Traversal& t, const std::vector<Cell>& guidance);
    // A leg the tracker adds, marked as never passed on the guidance path.
    static Leg added(Kind kind, Traversal t, Cell entry, std::optional<Cell> entrySide,
                     std::optional<Cell> exitSide, std::int32_t reach);
  };

  // What needs the map: how deep each traversal goes, and the goal's corridor and cell.
  void prepare(const StaticWorld& world);
  // Parked in (or pushed out of) the corridor its goal is in, with no traversal left: the parked
  // token, or nullopt once a clearing or re-entry traversal was started for update() to run.
  std::optional<Outcome> holdGoalCorridor(const StaticWorld& world, std::int64_t step,
                                          const Vec2& position, Cell cell,
                                          const ClaimVerdicts* claims,
                                          const std::vector<const AgentState*>& neighbours);
  // Parked in its goal's corridor: the end to clear out through for a neighbour inside it, on
  // the move, whose waypoint lies beyond this agent (one swept in without a token, which no
  // claim announces); nullopt when there is none.
  std::optional<int> endBeyondMe(const StaticWorld& world, const Vec2& position,
                                 const std::vector<const AgentState*>& neighbours) const;
  // Someone on the move inside its goal's corridor: not the time to claim the way back in.
  bool anyoneInside(const StaticWorld& world,
                    const std::vector<const AgentState*>& neighbours) const;
  CorridorToken parkedToken() const {
    return CorridorToken{agent_, goalCorridor_, 0, 0, TokenStatus::kParked, goalIndex_, true};
  }
  // Inserts a leg at `at` and makes it the next one.
  void insertLeg(std::size_t at, Leg leg);
  // Back at the entry side of the corridor it passed last: that traversal again, first.
  void retraceIfPushedBack(Cell cell);
  void addManoeuvre(Kind kind, int direction, Cell entry, std::optional<Cell> entrySide,
                    std::optional<Cell> exitSide, std::int32_t reach);
  // The main state machine over legs_[next_ ...]; nullopt once none is left.
  std::optional<Outcome> advance(const StaticWorld& world, std::int64_t step, const Vec2& position,
                                 Cell cell, const ClaimVerdicts* claims,
                                 const std::vector<const AgentState*>& neighbours);

  bool approaching(const StaticWorld& world, const Vec2& position,
                   const std::vector<const AgentState*>& neighbours) const;
  // Within corridor_approach of the corridor's first cell.
  bool atCorridor(const StaticWorld& world, const Vec2& position) const;
  // Steps until the agent could be at the corridor: 0 when it is; a claim is dated step + this.
  std::int64_t stepsToArrive(const StaticWorld& world, const Vec2& position) const;
  double distanceToEntry(const StaticWorld& world, const Vec2& position) const;
  CorridorToken token(TokenStatus status) const;
  // Out of the corridor into the cell beyond its exit, which it still holds the corridor in.
  bool stillInTheMouth(Cell cell) const;
  void finishTraversal();
  void trackProgress(Cell cell);
  std::optional<ObstacleSegment> mouth(const Grid& grid) const;

  // The handshake side (corridor_tracker_handshake.cpp); all no-ops without handshakes.
  CorridorHandshake* handshakeOf(int corridor);
  // The current leg's handshake claims what the tracker claims: its direction, dated claimStep_;
  // a claim dated afresh is a new claim. Nothing while it holds the grant or is inside.
  void syncClaim();
  // The grant for the current leg's claim, when the same-direction layer has let it ask.
  bool takeGrant();
  // Inside the current leg's corridor: entered by its grant, or, found inside without one (pushed
  // in, or taken there by a -MAPF group), holding it as soon as the handshake grants it.
  void holdInside();
  // Releases whatever the handshake of `corridor` claims or holds.
  void releaseHandshake(int corridor);
  // After each update(): releases every corridor but the current one, marks the goal's corridor
  // parked while the agent holds it parked, and leaves (kDone) the corridors no leg ahead uses.
  void settleHandshakes();
  // Under the handshake a re-dated claim is a new one, whose acknowledgements take two cycles to
  // come round: a claim dated afresh every step (an agent waiting away from the corridor) would
  // never be granted. It is re-dated only when its arrival has moved by more than the slack.
  bool redateUnderHandshake(std::int64_t arrival) const {
    return arrival > claimStep_ + kRedateSlackSteps || arrival < claimStep_ - kRedateSlackSteps;
  }
  static constexpr std::int64_t kRedateSlackSteps = 20;

  std::int32_t agent_;
  std::vector<Leg> legs_;  // the plan's traversals, in order, with the added ones among them
  std::vector<Cell> guidance_;
  std::size_t progress_ = 0;  // furthest guidance cell the agent has stood on, in a short window
  Cell progressCell_{-1, -1};
  std::size_t next_ = 0;
  Phase phase_ = Phase::kIdle;
  std::int64_t claimStep_ = 0;
  bool granted_ = false;
  // Starts inside its first corridor behind an agent of the other direction (fleet_plan.h): it
  // claims that traversal like a clearing one, from inside, until granted.
  bool startsBehind_ = false;
  bool startVerdictDue_ = false;  // its first claim is out: the next tokens bring the verdict
  // A granted agent that has not got kGrantProgress m nearer the corridor for
  // kGrantPatienceSteps gives the grant up. Half a metre is more than the shuffle of an agent
  // pressed in a crowd, which must not count as progress; 100 steps are ten times what a cell
  // takes at full speed, time for the crowd at the mouth to make way if it can.
  static constexpr double kGrantProgress = 0.5;
  static constexpr std::int64_t kGrantPatienceSteps = 100;
  double grantBest_ = 0.0;
  std::int64_t grantProgressStep_ = 0;
  bool prepared_ = false;
  double maxSpeed_ = -1.0;  // < 0: the parameters' (setMaxSpeed)
  int goalCorridor_ = -1;   // the corridor the goal is in, -1: none
  std::int32_t goalIndex_ = -1;
  // In its goal's corridor with its plan done (parked there, or clearing out of it), until it is
  // out: then it claims its way back in.
  bool holding_ = false;
  std::int64_t deferSince_ = 0;
  std::optional<AgentHandshakes> handshakes_;
};

}  // namespace corca
