#include "common/engine/simulation.h"

namespace corca {
namespace {

std::vector<Vec2> goalsOf(const std::vector<AgentTask>& tasks) {
  std::vector<Vec2> goals;
  goals.reserve(tasks.size());
  for (const AgentTask& t : tasks) goals.push_back(t.goal);
  return goals;
}

}  // namespace

Simulation::Simulation(std::shared_ptr<const StaticWorld> world,
                       const std::vector<AgentTask>& tasks, const FleetPlan& plan)
    : world_(std::move(world)),
      decisions_(tasks.size()),
      bus_(world_->grid.width() * world_->grid.cellSize(),
           world_->grid.height() * world_->grid.cellSize(), world_->params.observationRange),
      monitor_(world_->grid, world_->params, goalsOf(tasks)) {
  agents_.reserve(tasks.size());
  const Behaviour behaviour = behaviourOf(world_->params.algorithm);
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    agents_.emplace_back(static_cast<std::int32_t>(i), tasks[i].goal, plan.agents[i], behaviour,
                         world_->params.mapfStallWindow);
    positions_.push_back(tasks[i].start);
    velocities_.push_back(Vec2::Zero());
    decisions_[i].waypoint = tasks[i].goal;
  }
  for (std::size_t i = 0; i < agents_.size(); ++i) bus_.publish(stateOf(i));
}

AgentState Simulation::stateOf(std::size_t i) const {
  AgentState s;
  s.id = static_cast<std::int32_t>(i);
  s.step = step_;
  s.position = positions_[i];
  s.velocity = velocities_[i];
  s.preferredVelocity = decisions_[i].preferredVelocity;
  s.waypoint = decisions_[i].waypoint;
  s.mode = decisions_[i].mode;
  s.waitingCorridor = decisions_[i].waitingCorridor;
  s.waitingDirection = decisions_[i].waitingDirection;
  s.stalled = decisions_[i].stalled;
  s.queueing = decisions_[i].queueing;
  s.fallbackGroup = decisions_[i].fallbackGroup;
  return s;
}

void Simulation::step() {
  if (finished()) return;
  bus_.advance();
  for (std::size_t i = 0; i < agents_.size(); ++i) {
    bus_.deliver(positions_[i], static_cast<int>(i), inbox_.states);
    bus_.deliverTokens(agents_[i].corridorOfInterest(), inbox_.tokens);
    bus_.deliverFallback(static_cast<int>(i), positions_[i], inbox_.fallback);
    decisions_[i] =
        agents_[i].decide(*world_, step_, SelfState{positions_[i], velocities_[i]}, inbox_);
    if (agents_[i].fallbackSolvePending()) {
      if (observer_) observer_->solveStarted(i);
      agents_[i].solveFallback(*world_, step_, decisions_[i]);
      if (observer_) observer_->solveFinished(i);
    }
    if (const FallbackController* f = agents_[i].fallback(); f && f->timedOut())
      timedOutGroups_.emplace(f->timedOut()->initiator, f->timedOut()->requestStep);
  }
  const double dt = world_->params.dt;
  for (std::size_t i = 0; i < agents_.size(); ++i) {
    velocities_[i] = decisions_[i].velocity;
    positions_[i] += velocities_[i] * dt;
  }
  ++step_;
  for (std::size_t i = 0; i < agents_.size(); ++i) {
    bus_.publish(stateOf(i));
    if (decisions_[i].token) bus_.publish(*decisions_[i].token);
    bus_.publish(decisions_[i].fallback);
  }
  monitor_.observe(step_, positions_, velocities_);
}

FallbackStats Simulation::fallbackStats() const {
  FallbackStats s;
  for (const Agent& a : agents_) {
    if (const FallbackController* f = a.fallback()) {
      s.calls += f->solves();
      s.agents += f->solvedMembers();
      s.failed += f->solveFailures();
    }
  }
  s.failed += static_cast<std::int64_t>(timedOutGroups_.size());
  return s;
}

}  // namespace corca
