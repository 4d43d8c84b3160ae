#include "io/run_recorder.h"

#include "io/config_io.h"

namespace corca::io {

proto::RecordHeader recordHeader(const std::string& map, const std::string& scen,
                                 const StaticWorld& world, const std::vector<AgentTask>& tasks,
                                 const FleetPlan& plan, int every) {
  const Grid& grid = world.grid;
  const Params& params = world.params;
  proto::RecordHeader h;
  h.set_version(CORCA_VERSION);
  h.set_map(map);
  h.set_scen(scen);
  h.set_map_width(grid.width());
  h.set_map_height(grid.height());
  std::string blocked(static_cast<std::size_t>(grid.cellCount()), '\0');
  for (int i = 0; i < grid.cellCount(); ++i)
    blocked[static_cast<std::size_t>(i)] = grid.blocked(grid.cellOf(i)) ? 1 : 0;
  h.set_blocked(blocked);
  h.set_cell_size(grid.cellSize());
  *h.mutable_config() = toProto(params);
  for (const AgentTask& t : tasks) {
    h.add_starts(static_cast<float>(t.start.x()));
    h.add_starts(static_cast<float>(t.start.y()));
    h.add_goals(static_cast<float>(t.goal.x()));
    h.add_goals(static_cast<float>(t.goal.y()));
  }
  h.set_agents(static_cast<std::int32_t>(tasks.size()));
  h.set_algo(algorithmName(params.algorithm));
  h.set_every(every);
  // What the replay viewer draws on demand: plans and corridors are fixed for the run, so they
  // go in the header once rather than in frames.
  for (const AgentPlan& agent : plan.agents) {
    proto::AgentRoute* route = h.add_routes();
    for (const Cell& c : agent.guidance) route->add_guidance(grid.index(c));
    for (const Vec2& w : agent.waypoints) {
      route->add_waypoints(static_cast<float>(w.x()));
      route->add_waypoints(static_cast<float>(w.y()));
    }
  }
  for (const Corridor& corridor : world.corridors.corridors()) {
    proto::CellList* cells = h.add_corridors();
    for (const Cell& c : corridor.cells) cells->add_cells(grid.index(c));
  }
  return h;
}

void FrameEncoder::noteContacts(const RunMonitor& monitor) {
  for (const int i : monitor.agentsInContact()) contacts_.insert(i);
}

proto::RecordFrame FrameEncoder::encode(std::int64_t step, const std::vector<RecordedAgent>& agents,
                                        const RunMonitor& monitor, bool fallback) {
  proto::RecordFrame f;
  f.set_step(step);
  for (const int i : contacts_) f.add_contacts(i);
  contacts_.clear();
  std::string modes;
  std::string tokenStatus;
  std::string tokenDirection;
  last_.resize(agents.size());
  for (std::size_t i = 0; i < agents.size(); ++i) {
    const RecordedAgent& a = agents[i];
    f.add_positions(static_cast<float>(a.position.x()));
    f.add_positions(static_cast<float>(a.position.y()));
    modes.push_back(static_cast<char>(monitor.atGoal()[i] ? AgentMode::kParked : a.mode));
    const Snapshot now{static_cast<float>(a.waypoint.x()),
                       static_cast<float>(a.waypoint.y()),
                       a.token ? a.token->corridor : -1,
                       a.token ? a.token->claimStep : 0,
                       a.token ? 1 + static_cast<int>(a.token->status) : 0,
                       a.token ? a.token->direction : 0};
    if (first_ || !(now == last_[i])) {
      f.add_changed(static_cast<std::int32_t>(i));
      f.add_waypoints(now.x);
      f.add_waypoints(now.y);
      f.add_token_corridor(now.corridor);
      f.add_token_claim_step(now.claimStep);
      tokenStatus.push_back(static_cast<char>(now.status));
      tokenDirection.push_back(static_cast<char>(now.direction));
      last_[i] = now;
    }
  }
  first_ = false;
  f.set_modes(modes);
  f.set_token_status(tokenStatus);
  f.set_token_direction(tokenDirection);
  if (fallback && !agents.empty()) {
    std::string phases;
    for (const RecordedAgent& a : agents) {
      phases.push_back(static_cast<char>(a.fallbackPhase));
      f.add_fallback_group(a.fallbackGroup);
    }
    f.set_fallback_phase(phases);
  }
  return f;
}

}  // namespace corca::io
