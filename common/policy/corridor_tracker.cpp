#include "common/policy/corridor_tracker.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace corca {

CorridorTracker::CorridorTracker(std::int32_t agent, const AgentPlan& plan)
    : agent_(agent), traversals_(plan.traversals), guidance_(plan.guidance) {
  for (const Traversal& t : traversals_) {
    entryCells_.push_back(plan.guidance[static_cast<std::size_t>(t.firstPathIndex)]);
    entrySides_.push_back(
        t.entersFromOutside && t.firstPathIndex > 0
            ? std::optional<Cell>(plan.guidance[static_cast<std::size_t>(t.firstPathIndex - 1)])
            : std::nullopt);
    exitSides_.push_back(
        t.leavesToOutside
            ? std::optional<Cell>(plan.guidance[static_cast<std::size_t>(t.lastPathIndex + 1)])
            : std::nullopt);
  }
  kinds_.assign(traversals_.size(), Kind::kPlan);
  // Agents that start inside a corridor hold it from the start, ahead of every claim.
  if (!traversals_.empty() && !traversals_.front().entersFromOutside) {
    phase_ = Phase::kInside;
    claimStep_ = -1;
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
  while (next_ < traversals_.size() &&
         static_cast<std::size_t>(traversals_[next_].lastPathIndex) < progress_)
    ++next_;
  phase_ = Phase::kIdle;
  granted_ = false;
  claimStep_ = 0;
  if (next_ < traversals_.size() &&
      world.corridors.corridorAt(world.grid.cellAt(position)) == traversals_[next_].corridor) {
    phase_ = Phase::kInside;
    claimStep_ = -1;
  }
}

void CorridorTracker::prepare(const StaticWorld& world) {
  prepared_ = true;
  const CorridorMap& map = world.corridors;
  for (const Traversal& t : traversals_) {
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
    reach_.push_back(reach);
  }
  if (guidance_.empty()) return;
  goalCorridor_ = map.corridorAt(guidance_.back());
  goalIndex_ = map.indexInCorridor(guidance_.back());
}

int CorridorTracker::corridorOfInterest() const {
  return next_ < traversals_.size() ? traversals_[next_].corridor : -1;
}

std::vector<int> CorridorTracker::corridorsUsed() const {
  std::vector<int> ids;
  for (const Traversal& t : traversals_) ids.push_back(t.corridor);
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  return ids;
}

CorridorToken CorridorTracker::token(TokenStatus status) const {
  const Traversal& t = traversals_[next_];
  return CorridorToken{
      agent_,        t.corridor,        static_cast<std::int8_t>(t.direction), claimStep_, status,
      reach_[next_], !t.leavesToOutside};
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
  if (!entrySides_[next_]) return std::nullopt;
  const Cell in = entryCells_[next_];
  const Cell out = *entrySides_[next_];
  const Vec2 mid = 0.5 * (grid.centre(in) + grid.centre(out));
  const Vec2 along = grid.centre(in) - grid.centre(out);
  const Vec2 half = 0.5 * Vec2(-along.y(), along.x());
  ObstacleSegment wall{mid + half, mid - half};
  if (!onFreeSide(wall, grid.centre(out))) std::swap(wall.a, wall.b);
  return wall;
}

void CorridorTracker::insertTraversal(std::size_t at, Kind kind, Traversal t, Cell entry,
                                      std::optional<Cell> entrySide, std::optional<Cell> exitSide,
                                      std::int32_t reach) {
  // Never "passed" on the guidance path (advance() skips traversals the agent is beyond).
  t.firstPathIndex = t.lastPathIndex = std::numeric_limits<int>::max();
  const auto pos = [at](auto& v) { return v.begin() + static_cast<std::ptrdiff_t>(at); };
  traversals_.insert(pos(traversals_), t);
  entryCells_.insert(pos(entryCells_), entry);
  entrySides_.insert(pos(entrySides_), entrySide);
  exitSides_.insert(pos(exitSides_), exitSide);
  reach_.insert(pos(reach_), reach);
  kinds_.insert(pos(kinds_), kind);
  next_ = at;
  phase_ = Phase::kIdle;
  granted_ = false;
}

void CorridorTracker::retraceIfPushedBack(Cell cell) {
  if (phase_ != Phase::kIdle) return;
  const std::optional<Passage> passed = lastPassed();
  if (!passed || cell != passed->entrySide) return;
  if (next_ < traversals_.size() && traversals_[next_].corridor == passed->corridor) return;
  const std::size_t last = next_ - 1;
  insertTraversal(next_, Kind::kRetrace, traversals_[last], entryCells_[last], entrySides_[last],
                  exitSides_[last], reach_[last]);
}

bool CorridorTracker::stillInTheMouth(Cell cell) const {
  // Released the moment it left the corridor, an agent standing in the cell outside the exit was
  // met there by the first of the other direction, granted at once and heading in through that
  // cell: the two pressed head-on against the wall around the mouth (Gap, 200 agents). Held one
  // cell longer, the corridor stays its direction's, and the waiting agents step aside for it.
  // Not when that cell is its goal (it would hold the corridor for good), where the next corridor
  // of its way is entered from it (that one it must claim from there), or when clearing out of
  // its goal's corridor (it is out of the claimant's way once out of the corridor).
  if (kinds_[next_] == Kind::kClearing || !exitSides_[next_] || cell != *exitSides_[next_] ||
      cell == guidance_.back())
    return false;
  const std::size_t after = next_ + 1;
  return after >= traversals_.size() || entrySides_[after] != exitSides_[next_];
}

void CorridorTracker::finishTraversal() {
  ++next_;
  phase_ = Phase::kIdle;
  granted_ = false;
}

bool CorridorTracker::approaching(const StaticWorld& world, const Vec2& position,
                                  const std::vector<const AgentState*>& neighbours) const {
  const Traversal& t = traversals_[next_];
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
  return absSq(world.grid.centre(entryCells_[next_]) - position) <= reach * reach;
}

double CorridorTracker::distanceToEntry(const StaticWorld& world, const Vec2& position) const {
  return (world.grid.centre(entryCells_[next_]) - position).norm();
}

std::int64_t CorridorTracker::stepsToArrive(const StaticWorld& world, const Vec2& position) const {
  if (atCorridor(world, position)) return 0;
  const double distance = distanceToEntry(world, position);
  const double stride = world.params.maxSpeed * world.params.dt;
  return static_cast<std::int64_t>(std::ceil(distance / stride));
}

CorridorTracker::Outcome CorridorTracker::update(const StaticWorld& world, std::int64_t step,
                                                 const Vec2& position, bool parkedAtGoal,
                                                 const ClaimVerdicts* claims,
                                                 const std::vector<const AgentState*>& neighbours) {
  if (!prepared_) prepare(world);
  // Parked at its goal, the end of its route, an agent travels through no corridor any more:
  // one it still had to claim was passed on the way unnoticed (swept through). Holding it, or a
  // grant for it, would lock others out for good. Clearing out of the goal's corridor starts
  // from the goal itself and goes on.
  if (parkedAtGoal && !(next_ < traversals_.size() && kinds_[next_] == Kind::kClearing)) {
    next_ = traversals_.size();
    phase_ = Phase::kIdle;
    granted_ = false;
  }
  const Cell cell = world.grid.cellAt(position);
  trackProgress(cell);
  retraceIfPushedBack(cell);
  // Finishing one traversal may start the next, or the goal's corridor's manoeuvres, in the
  // same step; each round either returns or has started one.
  for (int round = 0; round < 3; ++round) {
    if (next_ >= traversals_.size())
      if (auto held = holdGoalCorridor(world, step, position, cell, claims, neighbours))
        return *held;
    if (auto outcome = advance(world, step, position, cell, claims, neighbours)) return *outcome;
  }
  return {};
}

std::optional<CorridorTracker::Outcome> CorridorTracker::advance(
    const StaticWorld& world, std::int64_t step, const Vec2& position, Cell cell,
    const ClaimVerdicts* claims, const std::vector<const AgentState*>& neighbours) {
  // One step may finish a traversal and start claiming the next: loop until settled.
  while (next_ < traversals_.size()) {
    const Traversal& t = traversals_[next_];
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
        // Nobody has seen the claim yet: keep going; the verdict comes with next step's tokens.
        return Outcome{token(TokenStatus::kClaim), false, {}, {}};
      case Phase::kClaiming:
        // Clearing out starts inside and still waits for its grant.
        if (inside && kinds_[next_] != Kind::kClearing) {
          phase_ = Phase::kInside;
          continue;
        }
        if (!granted_) {
          const std::int64_t batchLimit = world.params.corridorBatchLimitSteps();
          // No tokens at all is an empty digest: nobody else claims.
          const CorridorToken mine = token(TokenStatus::kClaim);
          const Grant verdict = claims ? claims->evaluate(mine, step, batchLimit)
                                       : ClaimDigest().evaluate(mine, step, batchLimit);
          granted_ = verdict == Grant::kGo;
          // The granted block below takes the agent's distance now as the first to beat.
          if (granted_) grantBest_ = std::numeric_limits<double>::infinity();
          // Away from the corridor (queueing behind the waiting ones, the temporary expansion)
          // a claim is dated by when the agent could arrive, afresh every step, so the order is
          // that of arrival at the corridor, not at the back of the crowd: there an early
          // claimant was buried for hundreds of steps while everyone waited for it (Gap, 200
          // agents). Re-dated after the verdict, so that it is judged by the claim everyone saw.
          if (!granted_)
            if (const std::int64_t away = stepsToArrive(world, position); away > 0)
              claimStep_ = step + away;
        }
        if (kinds_[next_] == Kind::kClearing) {
          if (!granted_) return Outcome{token(TokenStatus::kClaim), false, {}, {}};
          phase_ = Phase::kInside;
          continue;
        }
        // A grant is kept until the agent is through, as long as it gets nearer: the others of
        // its direction hold back for it. One that cannot get to the corridor, pressed back by
        // the crowd that gathered at the mouth after its grant, gives the grant up and claims
        // afresh, dated now, so that one already at the mouth goes first (Gap, 200 agents: held
        // for hundreds of steps, the grant ended in a fallback the crowd was too dense to solve).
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
        }
        return Outcome{token(TokenStatus::kClaim), true, mouth(world.grid), {}};
      case Phase::kInside:
        if (inside) {
          std::optional<Vec2> out;
          if (kinds_[next_] == Kind::kClearing) out = world.grid.centre(*exitSides_[next_]);
          return Outcome{token(TokenStatus::kEntered), false, {}, out};
        }
        // Pushed back out through the side it entered from: still waiting to pass.
        if (entrySides_[next_] && cell == *entrySides_[next_] &&
            exitSides_[next_] != entrySides_[next_]) {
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
