#include "common/policy/corridor_tracker.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/protocol/handshake_layer.h"

namespace corca {

CorridorTracker::Leg CorridorTracker::Leg::planned(const Traversal& t,
                                                   const std::vector<Cell>& guidance) {
  Leg leg;
  leg.traversal = t;
  leg.entryCell = guidance[static_cast<std::size_t>(t.firstPathIndex)];
  if (t.entersFromOutside && t.firstPathIndex > 0)
    leg.entrySide = guidance[static_cast<std::size_t>(t.firstPathIndex - 1)];
  if (t.leavesToOutside) leg.exitSide = guidance[static_cast<std::size_t>(t.lastPathIndex + 1)];
  return leg;
}

CorridorTracker::Leg CorridorTracker::Leg::added(Kind kind, Traversal t, Cell entry,
                                                 std::optional<Cell> entrySide,
                                                 std::optional<Cell> exitSide, std::int32_t reach) {
  // Never "passed" on the guidance path (advance() skips traversals the agent is beyond).
  t.firstPathIndex = t.lastPathIndex = std::numeric_limits<int>::max();
  return Leg{kind, t, entry, entrySide, exitSide, reach};
}

CorridorTracker::CorridorTracker(std::int32_t agent, const AgentPlan& plan)
    : agent_(agent), guidance_(plan.guidance) {
  for (const Traversal& t : plan.traversals) legs_.push_back(Leg::planned(t, plan.guidance));
  // Agents that start inside a corridor hold it from the start, ahead of every claim; one that
  // starts behind an agent of the other direction (fleet_plan.h) claims it, dated -1 as well, and
  // stays put until granted.
  if (!legs_.empty() && !legs_.front().traversal.entersFromOutside) {
    phase_ = plan.startsBehind ? Phase::kClaiming : Phase::kInside;
    claimStep_ = -1;
    startsBehind_ = plan.startsBehind;
  }
}

void CorridorTracker::resumeAt(const StaticWorld& world, const Vec2& position) {
  progress_ = 0;
  double bestSq = -1.0;
  for (std::size_t j = 0; j < guidance_.size(); ++j) {
    // Later cells win ties: the agent was on its way, not at the start.
    const double d = absSq(world.grid.centre(guidance_[j]) - position);
    if (bestSq < 0.0 || d <= bestSq) {
      bestSq = d;
      progress_ = j;
    }
  }
  progressCell_ = Cell{-1, -1};
  next_ = 0;
  while (next_ < legs_.size() &&
         static_cast<std::size_t>(legs_[next_].traversal.lastPathIndex) < progress_)
    ++next_;
  phase_ = Phase::kIdle;
  granted_ = false;
  startsBehind_ = false;
  claimStep_ = 0;
  if (next_ < legs_.size() &&
      world.corridors.corridorAt(world.grid.cellAt(position)) == legs_[next_].traversal.corridor) {
    phase_ = Phase::kInside;
    claimStep_ = -1;
  }
}

void CorridorTracker::prepare(const StaticWorld& world) {
  prepared_ = true;
  const CorridorMap& map = world.corridors;
  for (Leg& leg : legs_) {
    const Traversal& t = leg.traversal;
    // Counted from the end it enters by; the way back out of a U-turn, and a traversal that
    // starts inside, are taken to cover the whole corridor.
    std::int32_t reach = -1;
    const Corridor& corridor = map.corridors()[static_cast<std::size_t>(t.corridor)];
    const auto first = static_cast<std::size_t>(t.firstPathIndex);
    if (t.entersFromOutside && first > 0 &&
        corridor.ends[t.direction].outside == guidance_[first - 1]) {
      for (auto j = first; j <= static_cast<std::size_t>(t.lastPathIndex); ++j) {
        const std::int32_t index = map.indexInCorridor(guidance_[j]);
        if (reach < 0 || (t.direction == 0 ? index > reach : index < reach)) reach = index;
      }
    }
    leg.reach = reach;
  }
  if (guidance_.empty()) return;
  goalCorridor_ = map.corridorAt(guidance_.back());
  goalIndex_ = map.indexInCorridor(guidance_.back());
}

int CorridorTracker::corridorOfInterest() const {
  return next_ < legs_.size() ? legs_[next_].traversal.corridor : -1;
}

std::vector<int> CorridorTracker::corridorsUsed() const {
  std::vector<int> ids;
  for (const Leg& leg : legs_) ids.push_back(leg.traversal.corridor);
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  return ids;
}

CorridorToken CorridorTracker::token(TokenStatus status) const {
  const Leg& leg = legs_[next_];
  const Traversal& t = leg.traversal;
  return CorridorToken{
      agent_,    t.corridor,        static_cast<std::int8_t>(t.direction), claimStep_, status,
      leg.reach, !t.leavesToOutside};
}

void CorridorTracker::trackProgress(Cell cell) {
  if (cell == progressCell_) return;  // agents stay several steps in a cell
  progressCell_ = cell;
  // Agents leave their guidance path freely; a short look-ahead keeps a later revisit of a cell
  // from counting as progress.
  constexpr std::size_t kLookAhead = 32;
  const std::size_t end = std::min(guidance_.size(), progress_ + kLookAhead);
  for (std::size_t j = end; j-- > progress_;) {
    if (guidance_[j] == cell) {
      progress_ = j;
      return;
    }
  }
}

// The edge between the outside cell and the corridor's first cell, oriented with the outside on
// its right as obstacle segments are: a waiting agent must not be pushed through it, or it would
// be inside while the other direction may be granted.
std::optional<ObstacleSegment> CorridorTracker::mouth(const Grid& grid) const {
  const Leg& leg = legs_[next_];
  if (!leg.entrySide) return std::nullopt;
  const Cell in = leg.entryCell;
  const Cell out = *leg.entrySide;
  const Vec2 mid = 0.5 * (grid.centre(in) + grid.centre(out));
  const Vec2 along = grid.centre(in) - grid.centre(out);
  const Vec2 half = 0.5 * Vec2(-along.y(), along.x());
  ObstacleSegment wall{mid + half, mid - half};
  if (!onFreeSide(wall, grid.centre(out))) std::swap(wall.a, wall.b);
  return wall;
}

void CorridorTracker::insertLeg(std::size_t at, Leg leg) {
  if (handshakes_ && next_ < legs_.size()) releaseHandshake(legs_[next_].traversal.corridor);
  legs_.insert(legs_.begin() + static_cast<std::ptrdiff_t>(at), std::move(leg));
  next_ = at;
  phase_ = Phase::kIdle;
  granted_ = false;
}

void CorridorTracker::retraceIfPushedBack(Cell cell) {
  if (phase_ != Phase::kIdle) return;
  const std::optional<Passage> passed = lastPassed();
  if (!passed || cell != passed->entrySide) return;
  if (next_ < legs_.size() && legs_[next_].traversal.corridor == passed->corridor) return;
  const Leg& last = legs_[next_ - 1];
  insertLeg(next_, Leg::added(Kind::kRetrace, last.traversal, last.entryCell, last.entrySide,
                              last.exitSide, last.reach));
}

bool CorridorTracker::stillInTheMouth(Cell cell) const {
  // Released the moment it left the corridor, an agent standing in the cell outside the exit
  // would meet there the first of the other direction, granted at once and heading in through
  // that cell, and the two would press head-on against the wall around the mouth. Held one cell
  // longer, the corridor stays its direction's, and the waiting agents step aside for it.
  // Not when that cell is its goal (it would hold the corridor for good), where the next corridor
  // of its way is entered from it (that one it must claim from there), or when clearing out of
  // its goal's corridor (it is out of the claimant's way once out of the corridor).
  const Leg& leg = legs_[next_];
  if (leg.kind == Kind::kClearing || !leg.exitSide || cell != *leg.exitSide ||
      cell == guidance_.back())
    return false;
  const std::size_t after = next_ + 1;
  return after >= legs_.size() || legs_[after].entrySide != leg.exitSide;
}

void CorridorTracker::finishTraversal() {
  if (handshakes_) releaseHandshake(legs_[next_].traversal.corridor);
  ++next_;
  phase_ = Phase::kIdle;
  granted_ = false;
}

bool CorridorTracker::approaching(const StaticWorld& world, const Vec2& position,
                                  const std::vector<const AgentState*>& neighbours) const {
  const Traversal& t = legs_[next_].traversal;
  if (atCorridor(world, position)) return true;
  // The temporary expansion: an agent waiting for this corridor, same side, extends it.
  const double nearSq = world.params.expansionReach * world.params.expansionReach;
  for (const AgentState* n : neighbours) {
    if (n->waitingCorridor == t.corridor && n->waitingDirection == t.direction &&
        absSq(n->position - position) < nearSq) {
      return true;
    }
  }
  return false;
}

bool CorridorTracker::atCorridor(const StaticWorld& world, const Vec2& position) const {
  const double reach = world.params.corridorApproach;
  return absSq(world.grid.centre(legs_[next_].entryCell) - position) <= reach * reach;
}

double CorridorTracker::distanceToEntry(const StaticWorld& world, const Vec2& position) const {
  return (world.grid.centre(legs_[next_].entryCell) - position).norm();
}

std::int64_t CorridorTracker::stepsToArrive(const StaticWorld& world, const Vec2& position) const {
  if (atCorridor(world, position)) return 0;
  const double distance = distanceToEntry(world, position);
  const double stride = (maxSpeed_ < 0.0 ? world.params.maxSpeed : maxSpeed_) * world.params.dt;
  return static_cast<std::int64_t>(std::ceil(distance / stride));
}

CorridorTracker::Outcome CorridorTracker::update(const StaticWorld& world, std::int64_t step,
                                                 const Vec2& position, bool parkedAtGoal,
                                                 const ClaimVerdicts* claims,
                                                 const std::vector<const AgentState*>& neighbours) {
  if (!prepared_) prepare(world);
  // Under the handshake the other direction is the handshake's; the same-direction order and the
  // parked rules come from the group's newest tokens instead of this step's delivery.
  std::optional<HandshakeLayer> layer;
  if (handshakes_) claims = &layer.emplace(*handshakes_);
  // Parked at its goal, the end of its route, an agent travels through no corridor any more:
  // one it still had to claim was passed on the way unnoticed (swept through). Holding it, or a
  // grant for it, would lock others out for good. Clearing out of the goal's corridor starts
  // from the goal itself and goes on.
  if (parkedAtGoal && !(next_ < legs_.size() && legs_[next_].kind == Kind::kClearing)) {
    if (handshakes_ && next_ < legs_.size()) releaseHandshake(legs_[next_].traversal.corridor);
    next_ = legs_.size();
    phase_ = Phase::kIdle;
    granted_ = false;
  }
  const Cell cell = world.grid.cellAt(position);
  trackProgress(cell);
  retraceIfPushedBack(cell);
  // Finishing one traversal may start the next, or the goal's corridor's manoeuvres, in the
  // same step; each round either returns or has started one. Three rounds cover the longest
  // chain: the plan's last legs, a manoeuvre of the goal's corridor started after them, and the
  // next manoeuvre (the way back in) should that one end in the same step.
  constexpr int kRounds = 3;
  Outcome outcome;
  for (int round = 0; round < kRounds; ++round) {
    if (next_ >= legs_.size())
      if (auto held = holdGoalCorridor(world, step, position, cell, claims, neighbours)) {
        outcome = *held;
        break;
      }
    if (auto advanced = advance(world, step, position, cell, claims, neighbours)) {
      outcome = *advanced;
      break;
    }
  }
  if (handshakes_) settleHandshakes();
  return outcome;
}

std::optional<CorridorTracker::Outcome> CorridorTracker::advance(
    const StaticWorld& world, std::int64_t step, const Vec2& position, Cell cell,
    const ClaimVerdicts* claims, const std::vector<const AgentState*>& neighbours) {
  // One step may finish a traversal and start claiming the next: loop until settled.
  while (next_ < legs_.size()) {
    const Leg& leg = legs_[next_];
    const Traversal& t = leg.traversal;
    const bool inside = world.corridors.corridorAt(cell) == t.corridor;
    // Already beyond this corridor on the guidance path (it got through while not tracked as
    // inside, e.g. swept along): nothing left to claim.
    if (phase_ != Phase::kInside && progress_ > static_cast<std::size_t>(t.lastPathIndex)) {
      finishTraversal();
      continue;
    }
    switch (phase_) {
      case Phase::kDeferring: {
        // For at most the batch limit, so that a stream of claims cannot keep it out for good.
        const bool inTheWay =
            (claims && claims->clearingEnd(parkedToken())) || anyoneInside(world, neighbours);
        if (inTheWay && step - deferSince_ < world.params.corridorBatchLimitSteps())
          return Outcome{std::nullopt, true, mouth(world.grid), {}};
        phase_ = Phase::kIdle;
        continue;
      }
      case Phase::kIdle:
        if (!inside && !approaching(world, position, neighbours)) return Outcome{};
        phase_ = Phase::kClaiming;
        claimStep_ = step + stepsToArrive(world, position);
        syncClaim();
        // Nobody has seen the claim yet: keep going; the verdict comes with next step's tokens.
        return Outcome{token(TokenStatus::kClaim), false, {}, {}};
      case Phase::kClaiming: {
        // Clearing out, and starting behind, start inside and still wait for the grant.
        const bool claimsFromInside = leg.kind == Kind::kClearing || startsBehind_;
        if (inside && !claimsFromInside) {
          phase_ = Phase::kInside;
          continue;
        }
        // Starting behind, the first verdict needs the holder's first token, which comes with
        // next step's tokens: until then the agent waits.
        if (startsBehind_ && !startVerdictDue_) {
          startVerdictDue_ = true;
          return Outcome{token(TokenStatus::kClaim), true, {}, {}};
        }
        if (!granted_) {
          const std::int64_t batchLimit = world.params.corridorBatchLimitSteps();
          // No tokens at all is an empty digest: nobody else claims.
          const CorridorToken mine = token(TokenStatus::kClaim);
          syncClaim();
          const Grant verdict = claims ? claims->evaluate(mine, step, batchLimit)
                                       : ClaimDigest().evaluate(mine, step, batchLimit);
          // Under the handshake a kGo of the same-direction layer only lets it ask for the grant.
          granted_ = verdict == Grant::kGo && (!handshakes_ || takeGrant());
          // The granted block below takes the agent's distance now as the first to beat.
          if (granted_) grantBest_ = std::numeric_limits<double>::infinity();
          // Away from the corridor (queueing behind the waiting ones, the temporary expansion)
          // a claim is dated by when the agent could arrive, afresh every step, so the order is
          // that of arrival at the corridor, not at the back of the crowd: an early claimant
          // buried there would hold everyone back for as long as it takes to work its way out.
          // Re-dated after the verdict, so that it is judged by the claim everyone saw.
          if (!granted_)
            if (const std::int64_t away = stepsToArrive(world, position);
                away > 0 && !(handshakes_ && !redateUnderHandshake(step + away))) {
              claimStep_ = step + away;
              syncClaim();
            }
        }
        if (leg.kind == Kind::kClearing) {
          if (!granted_) return Outcome{token(TokenStatus::kClaim), false, {}, {}};
          phase_ = Phase::kInside;
          continue;
        }
        if (startsBehind_) {
          if (!granted_) return Outcome{token(TokenStatus::kClaim), true, {}, {}};
          startsBehind_ = false;
          phase_ = Phase::kInside;
          continue;
        }
        // A grant is kept until the agent is through, as long as it gets nearer: the others of
        // its direction hold back for it. One that cannot get to the corridor, pressed back by
        // the crowd that gathered at the mouth after its grant, gives the grant up and claims
        // afresh, dated now, so that one already at the mouth goes first: a grant held by one
        // that cannot use it only stalls the crowd, and leaves it too dense for a fallback to
        // solve.
        if (granted_) {
          const double distance = distanceToEntry(world, position);
          if (distance < grantBest_ - kGrantProgress) {
            grantBest_ = distance;
            grantProgressStep_ = step;
          }
          if (step - grantProgressStep_ < kGrantPatienceSteps)
            return Outcome{token(TokenStatus::kGranted), false, {}, {}};
          granted_ = false;
          claimStep_ = step + stepsToArrive(world, position);
          if (handshakes_) {
            releaseHandshake(t.corridor);
            syncClaim();
          }
        }
        return Outcome{token(TokenStatus::kClaim), true, mouth(world.grid), {}};
      }
      case Phase::kInside:
        if (handshakes_ && (inside || stillInTheMouth(cell))) holdInside();
        if (inside) {
          std::optional<Vec2> out;
          if (leg.kind == Kind::kClearing) out = world.grid.centre(*leg.exitSide);
          return Outcome{token(TokenStatus::kEntered), false, {}, out};
        }
        // Pushed back out through the side it entered from: still waiting to pass.
        if (leg.entrySide && cell == *leg.entrySide && leg.exitSide != leg.entrySide) {
          phase_ = Phase::kClaiming;
          continue;
        }
        if (stillInTheMouth(cell)) return Outcome{token(TokenStatus::kEntered), false, {}, {}};
        finishTraversal();
        continue;
    }
  }
  return std::nullopt;
}

}  // namespace corca
