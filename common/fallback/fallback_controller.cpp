#include "common/fallback/fallback_controller.h"

#include <algorithm>

#include "common/fallback/fallback_solver.h"

namespace corca {
namespace {

// Joins carry at most this many route points: enough to leave any window, small on the wire.
constexpr std::size_t kRoutePoints = 64;

// The earliest request in the inbox (groups ordered by request step, then initiator id), not
// counting the agent's own; nullptr when there is none.
const FallbackRequest* earliestRequest(const FallbackInbox& inbox, std::int32_t self) {
  const FallbackRequest* best = nullptr;
  for (const FallbackRequest* r : inbox.requests)
    if (r->group.initiator != self && (!best || r->group < best->group)) best = r;
  return best;
}

FallbackJoin joinMessage(const Grid& map, const FallbackSituation& self,
                         const FallbackGroupKey& group) {
  FallbackJoin j;
  j.sender = self.id;
  j.group = group;
  j.recipients = {group.initiator};
  j.position = self.position;
  j.goal = self.goal;
  const std::size_t n = std::min(self.route->size(), kRoutePoints);
  j.route.assign(self.route->begin(), self.route->begin() + static_cast<std::ptrdiff_t>(n));
  // Who is around, so that the leader knows the non-members of its window.
  for (const AgentState* s : *self.seen)
    j.seen.push_back(SeenAgent{s->id, map.index(map.cellAt(s->position))});
  return j;
}

// Any agent with a stalled state that is not in a group yet (parked agents count: they are not
// moving either).
bool stalledNeighbour(const FallbackSituation& self) {
  for (const AgentState* s : *self.seen)
    if (s->stalled && s->fallbackGroup < 0) return true;
  return false;
}

// A neighbour waiting for a corridor (C-ORCA*): the crowd around it is queueing by the token
// protocol, which lets the earliest claim through; a fallback there would only fight it.
bool queueingNeighbour(const FallbackSituation& self) {
  for (const AgentState* s : *self.seen)
    if (s->mode == AgentMode::kDrift) return true;
  return false;
}

}  // namespace

void FallbackController::join(const Grid& map, const FallbackSituation& self,
                              const FallbackRequest& request, FallbackOutbox& out) {
  phase_ = FallbackPhase::kJoined;
  group_ = request.group;
  out.joins.push_back(joinMessage(map, self, request.group));
  // Agents that heard the initiator pass the request on once: neighbours of neighbours join too.
  if (request.hop == 0) out.requests.push_back(FallbackRequest{self.id, request.group, 1});
}

void FallbackController::start(const FallbackPlan& plan, std::size_t index) {
  phase_ = FallbackPhase::kExecuting;
  group_ = plan.group;
  progress_ = PlanProgress(plan, index);
  partners_.clear();
  for (const MemberPath& p : plan.paths)
    if (p.agent != plan.paths[index].agent) partners_.push_back(p.agent);
  deadline_ = plan.deadline;
  lastAdvance_ = plan.group.requestStep + kFallbackCollectSteps;
}

FallbackCommand FallbackController::release() {
  phase_ = FallbackPhase::kNone;
  joins_.clear();
  solvePending_ = false;
  meter_.reset();
  return FallbackCommand{FallbackCommand::Kind::kReleased, Vec2::Zero()};
}

void FallbackController::settleAbandoned(std::int64_t step, const FallbackInbox& inbox,
                                         FallbackOutbox& out) {
  if (!abandoned_) return;
  for (const FallbackJoin* j : inbox.joins)
    if (j->group == abandoned_->group) abandoned_->joiners.push_back(j->sender);
  // Every join for it has arrived by the step its solve was due: release them all at once.
  if (step < abandoned_->group.requestStep + kFallbackCollectSteps) return;
  if (!abandoned_->joiners.empty()) {
    FallbackPlan release;
    release.sender = abandoned_->group.initiator;
    release.group = abandoned_->group;
    release.recipients = std::move(abandoned_->joiners);
    out.plans.push_back(std::move(release));
  }
  abandoned_.reset();
}

FallbackCommand FallbackController::update(const StaticWorld& world, const FallbackSituation& self,
                                           const FallbackInbox& inbox, FallbackOutbox& out) {
  const Params& params = world.params;
  timedOut_.reset();
  settleAbandoned(self.step, inbox, out);
  const FallbackCommand hold{FallbackCommand::Kind::kHold, self.position};
  switch (phase_) {
    case FallbackPhase::kNone: {
      // A parked agent is not moving and counts as stalled for its neighbours. Nudged off its goal
      // by a passing neighbour, it is not stalled itself: it had been waiting at its goal, not
      // stuck on its way. Its speed window starts afresh, or the parked steps' zero speeds would
      // start a group the step it left the goal tolerance.
      if (parkedLastStep_ && !self.parked) meter_.resetSpeeds();
      parkedOnce_ = parkedOnce_ || self.parked;
      parkedLastStep_ = self.parked;
      const double toGoal = (self.goal - self.position).norm();
      // Steps without progress count on across parking, but not while parked or nudged less than
      // a cell off the goal: two agents whose goals lie side by side in a one-cell aisle, each
      // pushing the other off its goal in turn, never stay off it long enough to count as
      // stalled, and would push each other to and fro for good.
      const bool nearItsGoal = parkedOnce_ && toGoal < world.grid.cellSize();
      // The steps spent waiting for a corridor are left out of the speed window: granted after a
      // long wait, an agent's window would be full of the wait's zero speeds, and it would start
      // a group the step it set off. Waiting restarts the progress count.
      if (self.waiting) {
        meter_.restartProgress();
      } else {
        meter_.add(self.speed);
        if (!self.parked && !nearItsGoal) meter_.addDistance(toGoal);
      }
      // Waiting for a corridor is C-ORCA*'s own remedy, not a deadlock: such an agent is not
      // stalled, and a crowd next to one is queueing behind it (queueingNeighbour).
      stalled_ = !self.waiting && meter_.stalled(params.mapfStallSpeed);
      if (const FallbackRequest* r = earliestRequest(inbox, self.id)) {
        stalled_ = false;
        join(world.grid, self, *r, out);
        return hold;
      }
      // Parked agents never start a group: only agents still on their way are deadlocked. Next to
      // a queue an agent starts none either, unless it is the granted one the queue waits for;
      // that one needs no stalled partner: the queue is held still for it by the protocol, so
      // it never counts as stalled, and a claimant standing on its way to the door would wait
      // for it for good.
      const bool queueNearby = queueingNeighbour(self);
      const bool partner = stalledNeighbour(self) || (self.granted && queueNearby);
      if (self.parked || !stalled_ || !partner || (queueNearby && !self.granted))
        return FallbackCommand{};
      stalled_ = false;
      phase_ = FallbackPhase::kCollecting;
      group_ = FallbackGroupKey{self.id, self.step};
      joins_.clear();
      out.requests.push_back(FallbackRequest{self.id, group_, 0});
      return hold;
    }
    case FallbackPhase::kCollecting: {
      for (const FallbackJoin* j : inbox.joins)
        if (j->group == group_) joins_.push_back(*j);
      if (self.step < group_.requestStep + kFallbackCollectSteps) {
        // Requests that met: the earlier group (then the lower initiator) wins, this one's
        // joiners are released and its initiator joins the winner.
        const FallbackRequest* r = earliestRequest(inbox, self.id);
        if (r && r->group < group_) {
          abandoned_ = Abandoned{group_, {}};
          for (const FallbackJoin& j : joins_) abandoned_->joiners.push_back(j.sender);
          joins_.clear();
          join(world.grid, self, *r, out);
        }
        return hold;
      }
      joins_.push_back(joinMessage(world.grid, self, group_));
      solvePending_ = true;
      return hold;
    }
    case FallbackPhase::kJoined: {
      for (const FallbackPlan* p : inbox.plans) {
        if (p->group != group_) continue;
        for (std::size_t i = 0; i < p->paths.size() && p->solved; ++i) {
          if (p->paths[i].agent == self.id) {
            start(*p, i);
            return execute(world, self, inbox, out);
          }
        }
        return release();
      }
      if (self.step > group_.requestStep + kFallbackCollectSteps + kFallbackJoinGrace)
        return release();
      return hold;
    }
    case FallbackPhase::kExecuting:
      return execute(world, self, inbox, out);
  }
  return FallbackCommand{};
}

void FallbackController::solve(const StaticWorld& world, std::int64_t step, FallbackOutbox& out) {
  solvePending_ = false;
  std::sort(joins_.begin(), joins_.end(),
            [](const FallbackJoin& a, const FallbackJoin& b) { return a.sender < b.sender; });
  joins_.erase(std::unique(joins_.begin(), joins_.end(),
                           [](const FallbackJoin& a, const FallbackJoin& b) {
                             return a.sender == b.sender;
                           }),
               joins_.end());
  if (joins_.size() < 2) {  // nobody answered: nothing to coordinate
    release();
    return;
  }
  FallbackSolve s = solveFallbackGroup(world, group_, step, joins_);
  ++solves_;
  solvedMembers_ += static_cast<std::int64_t>(joins_.size());
  const FallbackPlan plan = s.plan;
  out.plans.push_back(std::move(s.plan));
  if (!plan.solved) {
    ++solveFailures_;
    release();
    return;
  }
  for (std::size_t i = 0; i < plan.paths.size(); ++i)
    if (plan.paths[i].agent == group_.initiator) start(plan, i);
  joins_.clear();
}

FallbackCommand FallbackController::execute(const StaticWorld& world, const FallbackSituation& self,
                                            const FallbackInbox& inbox, FallbackOutbox& out) {
  for (const FallbackProgress* p : inbox.progress)
    if (p->group == group_ && progress_.heard(p->sender, p->reached)) lastAdvance_ = self.step;
  if (self.step >= deadline_ || self.step - lastAdvance_ > kFallbackIdleSteps) {
    timedOut_ = group_;
    return release();
  }
  const Grid& map = world.grid;
  const double reachSq = kFallbackReach * kFallbackReach * map.cellSize() * map.cellSize();
  const auto centre = [&](std::size_t i) { return map.centre(map.cellOf(progress_.path()[i])); };
  std::optional<Vec2> target;
  const std::int32_t before = progress_.reached();
  if (progress_.reached() < 0) {
    if (absSq(centre(0) - self.position) < reachSq)
      progress_.reach(0);
    else
      target = centre(0);
  }
  while (!target && progress_.reached() >= 0 && !progress_.done()) {
    const auto next = static_cast<std::size_t>(progress_.reached() + 1);
    if (!progress_.mayEnter(next)) break;
    if (progress_.path()[next] == progress_.path()[next - 1] ||
        absSq(centre(next) - self.position) < reachSq) {
      progress_.reach(static_cast<std::int32_t>(next));
      continue;
    }
    target = centre(next);
  }
  if (progress_.reached() != before) lastAdvance_ = self.step;
  out.progress.push_back(FallbackProgress{self.id, group_, partners_, progress_.reached()});
  if (progress_.done()) {
    const Vec2 localGoal = centre(progress_.path().size() - 1);
    release();
    return FallbackCommand{FallbackCommand::Kind::kFinished, localGoal};
  }
  if (!target) target = centre(static_cast<std::size_t>(progress_.reached()));
  return FallbackCommand{FallbackCommand::Kind::kMove, *target};
}

}  // namespace corca
