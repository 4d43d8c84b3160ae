#include "io/plan_io.h"

#include <cmath>
#include <fstream>
#include <stdexcept>

#include "common/map/input_error.h"
#include "io/config_io.h"

namespace corca::io {
namespace {

// Plans store float64, so a start written and read back compares equal; the slack covers
// scenarios that round their coordinates differently.
constexpr double kSameSpot = 1e-6;

proto::Traversal toProto(const Traversal& t) {
  proto::Traversal p;
  p.set_corridor(t.corridor);
  p.set_direction(t.direction);
  p.set_first_path_index(t.firstPathIndex);
  p.set_last_path_index(t.lastPathIndex);
  p.set_enters_from_outside(t.entersFromOutside);
  p.set_leaves_to_outside(t.leavesToOutside);
  return p;
}

}  // namespace

proto::GuidanceSummary toProto(const GuidanceSummary& guidance) {
  proto::GuidanceSummary g;
  g.set_solved(guidance.solved);
  g.set_failure(guidance.failure);
  g.set_sum_of_costs(static_cast<double>(guidance.sumOfCosts));
  g.set_sum_of_shortest(static_cast<double>(guidance.sumOfShortest));
  return g;
}

proto::PlanFile toPlanFile(const FleetPlan& plan, const Params& params, const Grid& grid,
                           const std::vector<AgentTask>& tasks, const std::string& map,
                           const std::string& scen) {
  proto::PlanFile f;
  f.set_version(CORCA_VERSION);
  f.set_map(map);
  f.set_scen(scen);
  f.set_map_width(grid.width());
  f.set_map_height(grid.height());
  *f.mutable_config() = io::toProto(params);
  *f.mutable_guidance() = toProto(plan.guidance);
  for (std::size_t i = 0; i < plan.agents.size(); ++i) {
    const AgentPlan& a = plan.agents[i];
    auto* out = f.add_agents();
    for (const Vec2& w : a.waypoints) {
      out->add_waypoints(w.x());
      out->add_waypoints(w.y());
    }
    for (const Cell& c : a.guidance) {
      out->add_guidance(c.x);
      out->add_guidance(c.y);
    }
    for (const Traversal& t : a.traversals) *out->add_traversals() = toProto(t);
    out->set_start_x(tasks[i].start.x());
    out->set_start_y(tasks[i].start.y());
    out->set_goal_x(tasks[i].goal.x());
    out->set_goal_y(tasks[i].goal.y());
  }
  for (std::size_t c = 0; c < plan.dependencyGroups.size(); ++c) {
    const auto& members = plan.dependencyGroups[c];
    if (members[0].empty() && members[1].empty()) continue;
    auto* group = f.add_groups();
    group->set_corridor(static_cast<std::int32_t>(c));
    for (int id : members[0]) group->add_direction0(id);
    for (int id : members[1]) group->add_direction1(id);
  }
  return f;
}

void writePlanFile(const std::string& path, const proto::PlanFile& plan) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out || !plan.SerializeToOstream(&out) || !out.flush()) {
    throw std::runtime_error("cannot write plan file " + path);
  }
}

proto::PlanFile readPlanFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "cannot read file");
  proto::PlanFile plan;
  if (!plan.ParseFromIstream(&in) || plan.agents_size() == 0) {
    throw InputError(path, 0, "not a corca plan file");
  }
  return plan;
}

FleetPlan fromPlanFile(const proto::PlanFile& file, const std::string& path, const Grid& grid,
                       const std::vector<AgentTask>& tasks, const std::string& map) {
  if (file.map() != map)
    throw InputError(path, 0, "plan is for map " + file.map() + ", not " + map);
  if (file.map_width() != grid.width() || file.map_height() != grid.height()) {
    throw InputError(path, 0,
                     "plan is for a " + std::to_string(file.map_width()) + "x" +
                         std::to_string(file.map_height()) + " map");
  }
  if (file.agents_size() != static_cast<int>(tasks.size())) {
    throw InputError(path, 0,
                     "plan has " + std::to_string(file.agents_size()) + " agents, the run has " +
                         std::to_string(tasks.size()));
  }
  FleetPlan plan;
  plan.guidance =
      GuidanceSummary{file.has_guidance(), file.guidance().solved(), file.guidance().failure(),
                      static_cast<std::int64_t>(file.guidance().sum_of_costs()),
                      static_cast<std::int64_t>(file.guidance().sum_of_shortest())};
  for (int i = 0; i < file.agents_size(); ++i) {
    const proto::AgentPlanRecord& r = file.agents(i);
    const AgentTask& task = tasks[static_cast<std::size_t>(i)];
    if ((Vec2(r.start_x(), r.start_y()) - task.start).norm() > kSameSpot ||
        (Vec2(r.goal_x(), r.goal_y()) - task.goal).norm() > kSameSpot) {
      throw InputError(
          path, 0,
          "agent " + std::to_string(i) + ": plan start or goal differs from the scenario's");
    }
    if (r.waypoints_size() < 2 || r.waypoints_size() % 2 != 0 || r.guidance_size() % 2 != 0) {
      throw InputError(path, 0, "agent " + std::to_string(i) + ": malformed waypoints or guidance");
    }
    AgentPlan a;
    for (int k = 0; k + 1 < r.waypoints_size(); k += 2)
      a.waypoints.emplace_back(r.waypoints(k), r.waypoints(k + 1));
    for (int k = 0; k + 1 < r.guidance_size(); k += 2) {
      const Cell c{r.guidance(k), r.guidance(k + 1)};
      if (grid.blocked(c))
        throw InputError(path, 0,
                         "agent " + std::to_string(i) + ": guidance crosses a blocked cell");
      a.guidance.push_back(c);
    }
    for (const proto::Traversal& t : r.traversals()) {
      if (t.first_path_index() < 0 || t.last_path_index() < t.first_path_index() ||
          t.last_path_index() >= static_cast<int>(a.guidance.size()) ||
          (t.leaves_to_outside() &&
           t.last_path_index() + 1 >= static_cast<int>(a.guidance.size())) ||
          (t.enters_from_outside() && t.first_path_index() == 0)) {
        throw InputError(
            path, 0,
            "agent " + std::to_string(i) + ": corridor traversal outside its guidance path");
      }
      a.traversals.push_back(Traversal{t.corridor(), t.direction(), t.first_path_index(),
                                       t.last_path_index(), t.enters_from_outside(),
                                       t.leaves_to_outside()});
    }
    plan.agents.push_back(std::move(a));
  }
  markStartsBehind(plan.agents);
  return plan;
}

}  // namespace corca::io
