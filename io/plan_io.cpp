#include "io/plan_io.h"

#include <google/protobuf/stubs/logging.h>

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "common/map/input_error.h"
#include "common/world/static_world.h"  // CorridorMap
#include "io/config_io.h"
#include "io/input_file.h"
#include "io/output_file.h"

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
  f.set_map_digest(mapDigest(grid));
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
    // A body other than the parameters' is written out; the plan is what every process reads.
    if (i < plan.bodies.size()) {
      if (plan.bodies[i].radius != params.radius) out->set_radius(plan.bodies[i].radius);
      if (plan.bodies[i].maxSpeed != params.maxSpeed) out->set_max_speed(plan.bodies[i].maxSpeed);
    }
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

std::uint64_t mapDigest(const Grid& grid) {
  std::uint64_t h = 14695981039346656037ull;
  const auto mix = [&h](std::uint64_t byte) {
    h ^= byte;
    h *= 1099511628211ull;
  };
  for (const int v : {grid.width(), grid.height()})
    for (int shift = 0; shift < 32; shift += 8)
      mix((static_cast<std::uint32_t>(v) >> shift) & 0xff);
  for (int y = 0; y < grid.height(); ++y)
    for (int x = 0; x < grid.width(); ++x) mix(grid.blocked(Cell{x, y}) ? 1 : 0);
  return h == 0 ? 1 : h;
}

void writePlanFile(const std::string& path, const proto::PlanFile& plan) {
  std::string bytes;
  if (!plan.SerializeToString(&bytes)) throw std::runtime_error("cannot write plan file " + path);
  writeFileAtomically(path, bytes);
}

proto::PlanFile readPlanFile(const std::string& path) {
  const std::string bytes = readInputFile(path);
  // Protobuf would log a line of its own about a string field that is not UTF-8.
  const google::protobuf::LogSilencer quiet;
  proto::PlanFile plan;
  if (!plan.ParseFromString(bytes) || plan.agents_size() == 0) {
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
  if (file.map_digest() != 0 && file.map_digest() != mapDigest(grid)) {
    throw InputError(
        path, 0,
        "plan is for another map named " + file.map() + " of the same size (its cells differ)");
  }
  if (file.agents_size() != static_cast<int>(tasks.size())) {
    throw InputError(path, 0,
                     "plan has " + std::to_string(file.agents_size()) + " agents, the run has " +
                         std::to_string(tasks.size()));
  }
  // The bodies' defaults and rules are the plan's own parameters.
  const Params planned = applyConfig(file.config(), Params{}, path);
  const CorridorMap corridors(grid);
  const int corridorCount = static_cast<int>(corridors.corridors().size());
  const double extentX = grid.width() * grid.cellSize();
  const double extentY = grid.height() * grid.cellSize();
  FleetPlan plan;
  plan.guidance =
      GuidanceSummary{file.has_guidance(), file.guidance().solved(), file.guidance().failure(),
                      static_cast<std::int64_t>(file.guidance().sum_of_costs()),
                      static_cast<std::int64_t>(file.guidance().sum_of_shortest())};
  for (int i = 0; i < file.agents_size(); ++i) {
    const proto::AgentPlanRecord& r = file.agents(i);
    const AgentTask& task = tasks[static_cast<std::size_t>(i)];
    // Written as !(close) so that a NaN start or goal, whose distance is NaN, is refused too.
    if (!((Vec2(r.start_x(), r.start_y()) - task.start).norm() <= kSameSpot) ||
        !((Vec2(r.goal_x(), r.goal_y()) - task.goal).norm() <= kSameSpot)) {
      throw InputError(
          path, 0,
          "agent " + std::to_string(i) + ": plan start or goal differs from the scenario's");
    }
    if (r.waypoints_size() < 2 || r.waypoints_size() % 2 != 0 || r.guidance_size() % 2 != 0) {
      throw InputError(path, 0, "agent " + std::to_string(i) + ": malformed waypoints or guidance");
    }
    const auto bad = [&](const std::string& what) {
      return InputError(path, 0, "agent " + std::to_string(i) + ": " + what);
    };
    const AgentBody body{r.has_radius() ? r.radius() : planned.radius,
                         r.has_max_speed() ? r.max_speed() : planned.maxSpeed};
    if (auto problem = checkBody(body, planned)) throw bad(*problem);
    const AgentBody asked = bodyOf(task, planned);
    if (asked.radius != body.radius || asked.maxSpeed != body.maxSpeed) {
      std::ostringstream why;
      why << "the plan's radius " << body.radius << " and max_speed " << body.maxSpeed
          << " differ from the scenario's " << asked.radius << " and " << asked.maxSpeed
          << " (the plan is authoritative: plan the scenario again)";
      throw bad(why.str());
    }
    plan.bodies.push_back(body);
    AgentPlan a;
    for (int k = 0; k + 1 < r.waypoints_size(); k += 2) {
      const double x = r.waypoints(k);
      const double y = r.waypoints(k + 1);
      // Written as !(inside) so that NaN, which compares false with everything, is refused too.
      if (!(x >= 0.0 && x <= extentX && y >= 0.0 && y <= extentY))
        throw bad("waypoint " + std::to_string(k / 2) + " is not a point on the map");
      a.waypoints.emplace_back(x, y);
    }
    for (int k = 0; k + 1 < r.guidance_size(); k += 2) {
      const Cell c{r.guidance(k), r.guidance(k + 1)};
      if (grid.blocked(c)) throw bad("guidance crosses a blocked cell or leaves the map");
      // Each cell of a guidance path is its predecessor or one of its 4-neighbours.
      if (!a.guidance.empty() &&
          std::abs(c.x - a.guidance.back().x) + std::abs(c.y - a.guidance.back().y) > 1)
        throw bad("guidance jumps between cells that are not neighbours");
      a.guidance.push_back(c);
    }
    for (const proto::Traversal& t : r.traversals()) {
      if (t.first_path_index() < 0 || t.last_path_index() < t.first_path_index() ||
          t.last_path_index() >= static_cast<int>(a.guidance.size()) ||
          (t.leaves_to_outside() &&
           t.last_path_index() + 1 >= static_cast<int>(a.guidance.size())) ||
          (t.enters_from_outside() && t.first_path_index() == 0)) {
        throw bad("corridor traversal outside its guidance path");
      }
      if (t.corridor() < 0 || t.corridor() >= corridorCount)
        throw bad("corridor traversal names corridor " + std::to_string(t.corridor()) +
                  ", the map has " + std::to_string(corridorCount));
      if (t.direction() != 0 && t.direction() != 1)
        throw bad("corridor traversal direction must be 0 or 1");
      for (int k = t.first_path_index(); k <= t.last_path_index(); ++k)
        if (corridors.corridorAt(a.guidance[static_cast<std::size_t>(k)]) != t.corridor())
          throw bad("corridor traversal covers cells outside corridor " +
                    std::to_string(t.corridor()));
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
