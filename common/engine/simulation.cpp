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
      fleet_(world_, tasks, plan, 0, static_cast<std::int32_t>(tasks.size())),
      bus_(busFor(*world_)),
      monitor_(world_->grid, world_->params, goalsOf(tasks)),
      fastest_(fastestSpeed(plan.bodies, world_->params)) {
  if (!uniformBodies(plan.bodies, world_->params)) monitor_.useRadii(radiiOf(plan.bodies));
  fleet_.publishTo(bus_, 0);
}

void Simulation::step() {
  if (finished()) return;
  bus_.advance();
  fleet_.step(step_, bus_);
  ++step_;
  fleet_.publishTo(bus_, step_);
  monitor_.observeTokens(fleet_.tokens(), fleet_.handshakeTokens());
  monitor_.observe(step_, fleet_.positions(), fleet_.velocities());
}

}  // namespace corca
