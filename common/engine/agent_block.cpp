#include "common/engine/agent_block.h"

#include <stdexcept>

namespace corca {

AgentBlock::AgentBlock(std::shared_ptr<const StaticWorld> world,
                       const std::vector<AgentTask>& tasks, const FleetPlan& plan,
                       std::int32_t first, std::int32_t count)
    : world_(std::move(world)), first_(first) {
  if (first < 0 || count < 0 ||
      static_cast<std::size_t>(first) + static_cast<std::size_t>(count) > tasks.size()) {
    throw std::invalid_argument("agent block outside the fleet");
  }
  const Behaviour behaviour = behaviourOf(world_->params.algorithm);
  // Robots of different sizes and speeds (issue 21 item 3) share the plan's bodies; a fleet of
  // one kind decides exactly as without them.
  std::shared_ptr<const std::vector<AgentBody>> bodies;
  if (!uniformBodies(plan.bodies, world_->params)) {
    if (plan.bodies.size() != tasks.size())
      throw std::invalid_argument("agent block: the plan's bodies are not the fleet's");
    bodies = std::make_shared<const std::vector<AgentBody>>(plan.bodies);
  }
  agents_.reserve(static_cast<std::size_t>(count));
  for (std::int32_t id = first; id < first + count; ++id) {
    const auto i = static_cast<std::size_t>(id);
    agents_.emplace_back(id, tasks[i].goal, plan.agents[i], behaviour,
                         world_->params.mapfStallWindow);
    agents_.back().useBodies(bodies);
    positions_.push_back(tasks[i].start);
    velocities_.push_back(Vec2::Zero());
    Decision initial;
    initial.waypoint = tasks[i].goal;
    decisions_.push_back(initial);
  }
  if (world_->params.tokenProtocolOr(TokenProtocol::kStep) == TokenProtocol::kHandshake)
    useHandshakes(plan);
}

void AgentBlock::useHandshakes(const FleetPlan& plan) {
  if (!behaviourOf(world_->params.algorithm).dependencies || handshaking_) return;
  handshaking_ = true;
  // The groups from the agents' traversals: what FleetPlan::dependencyGroups holds where the plan
  // was made in this process, and what a plan read from a file (a DDS run's) still has when its
  // groups were not kept. Both runtimes build the same ones.
  groups_.clear();
  for (std::size_t i = 0; i < plan.agents.size(); ++i)
    for (const Traversal& t : plan.agents[i].traversals) {
      if (t.corridor < 0) continue;
      const auto c = static_cast<std::size_t>(t.corridor);
      if (groups_.size() <= c) groups_.resize(c + 1);
      auto& members = groups_[c][t.direction & 1];
      if (members.empty() || members.back() != static_cast<int>(i))
        members.push_back(static_cast<int>(i));
    }
  for (Agent& a : agents_) a.useHandshakes(AgentHandshakes(a.id(), groups_));
}

void AgentBlock::restartHandshakes(std::uint32_t incarnation) {
  if (!handshaking_) return;
  for (Agent& a : agents_) {
    AgentHandshakes h(a.id(), groups_);
    h.startIncarnation(incarnation);
    a.restartHandshakes(std::move(h));
  }
}

void AgentBlock::memberLost(std::int32_t id) {
  for (Agent& a : agents_)
    if (AgentHandshakes* h = a.handshakes()) h->memberLost(id);
}

void AgentBlock::resume(const std::vector<Vec2>& fleetPositions) {
  for (std::size_t i = 0; i < agents_.size(); ++i) {
    const auto id = static_cast<std::size_t>(agents_[i].id());
    if (id >= fleetPositions.size()) throw std::invalid_argument("resume: no position for agent");
    positions_[i] = fleetPositions[id];
    velocities_[i] = Vec2::Zero();
    agents_[i].resumeAt(*world_, positions_[i]);
    decisions_[i] = Decision{};
    decisions_[i].waypoint = agents_[i].goal();
  }
}

AgentState AgentBlock::stateOf(std::size_t local, std::int64_t step) const {
  const Decision& d = decisions_[local];
  AgentState s;
  s.id = agents_[local].id();
  s.step = step;
  s.position = positions_[local];
  s.velocity = velocities_[local];
  s.preferredVelocity = d.preferredVelocity;
  s.waypoint = d.waypoint;
  s.mode = d.mode;
  s.waitingCorridor = d.waitingCorridor;
  s.waitingDirection = d.waitingDirection;
  s.stalled = d.stalled;
  s.queueing = d.queueing;
  s.fallbackGroup = d.fallbackGroup;
  return s;
}

std::vector<AgentState> AgentBlock::states(std::int64_t step) const {
  std::vector<AgentState> out;
  out.reserve(agents_.size());
  for (std::size_t i = 0; i < agents_.size(); ++i) out.push_back(stateOf(i, step));
  return out;
}

std::vector<CorridorToken> AgentBlock::tokens() const {
  std::vector<CorridorToken> out;
  for (const Decision& d : decisions_)
    if (d.token) out.push_back(*d.token);
  return out;
}

void AgentBlock::publishTo(LocalBus& bus, std::int64_t step) {
  for (std::size_t i = 0; i < agents_.size(); ++i) {
    bus.publish(stateOf(i, step));
    if (decisions_[i].token) bus.publish(*decisions_[i].token);
    bus.publish(decisions_[i].fallback);
  }
  for (const HandshakeToken& t : handshakeOut_) bus.publish(t);
}

FallbackStats AgentBlock::fallbackStats() const {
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

void AgentBlock::step(std::int64_t step, LocalBus& bus) {
  decide(step, bus);
  const double dt = world_->params.dt;
  for (std::size_t i = 0; i < agents_.size(); ++i) {
    velocities_[i] = decisions_[i].velocity;
    positions_[i] += velocities_[i] * dt;
  }
}

void AgentBlock::command(const std::vector<Vec2>& velocities) {
  if (velocities.size() != agents_.size())
    throw std::invalid_argument("command: one velocity per hosted agent");
  velocities_ = velocities;
}

void AgentBlock::limitVelocities(std::size_t local, std::vector<HalfPlane> trackable) {
  if (trackable_.size() < agents_.size()) trackable_.resize(agents_.size());
  trackable_.at(local) = std::move(trackable);
}

void AgentBlock::sense(std::size_t local, const Vec2& position) {
  positions_.at(local) = position;
}

void AgentBlock::decide(std::int64_t step, LocalBus& bus) {
  handshakeOut_.clear();
  for (std::size_t i = 0; i < agents_.size(); ++i) {
    // A handshake cycle: what arrived, then the tracker's intents (in decide), then publish.
    // States first: under faults that offers the agent this step's packets, in which the
    // handshake tokens ride (faulty_delivery.h).
    bus.deliver(positions_[i], agents_[i].id(), inbox_.states);
    AgentHandshakes* handshakes = agents_[i].handshakes();
    if (handshakes) {
      bus.deliverHandshakes(agents_[i].id(), handshakes->corridors(), handshakeIn_);
      for (const HandshakeToken* t : handshakeIn_) handshakes->receive(*t);
    }
    inbox_.claims = agents_[i].corridorToHear() >= 0 ? &bus : nullptr;
    bus.deliverFallback(agents_[i].id(), positions_[i], inbox_.fallback);
    decisions_[i] = agents_[i].decide(
        *world_, step,
        SelfState{positions_[i], velocities_[i],
                  i < trackable_.size() ? std::span<const HalfPlane>(trackable_[i])
                                        : std::span<const HalfPlane>()},
        inbox_);
    if (agents_[i].fallbackSolvePending()) {
      const auto id = static_cast<std::size_t>(agents_[i].id());
      if (observer_) observer_->solveStarted(id);
      agents_[i].solveFallback(*world_, step, decisions_[i]);
      if (observer_) observer_->solveFinished(id);
    }
    if (const FallbackController* f = agents_[i].fallback(); f && f->timedOut())
      timedOutGroups_.emplace(f->timedOut()->initiator, f->timedOut()->requestStep);
    if (handshakes)
      for (HandshakeToken& t : handshakes->publish()) handshakeOut_.push_back(std::move(t));
  }
}

}  // namespace corca
