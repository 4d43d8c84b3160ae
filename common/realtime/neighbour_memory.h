// Neighbours as a wall-clock agent knows them (issue 21, item 1, "Stale states cost speed, never
// safety"; docs/realtime.md). Every state carries the time its position held on the sender's
// clock (run seconds; the robots' clocks agree within a skew bound) and the command the sender
// keeps until its next cycle. A state up to one cycle old is exact after moving it by that
// command, as in lock-step; older than that the sender may have turned or reversed, so it is not
// extrapolated further and its disc grows by max speed times the excess age. A position heard
// without a command (a beacon) grows from its own time. Nobody is forgotten: a silent
// neighbour's disc keeps growing, and agents slow down while it could reach them. Pure: times
// are numbers.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <vector>

#include "common/protocol/messages.h"

namespace corca {

struct AgingRule {
  double period = 0.1;     // s of run time per cycle: how long a state's command holds
  double maxSpeed = 1.0;   // m/s, of every robot
  double clockSkew = 0.0;  // s, bound on the offset between any two robots' clocks
};

class NeighbourMemory {
 public:
  explicit NeighbourMemory(AgingRule rule) : rule_(rule) {}

  enum class Heard {
    kKept,        // newer than what was known: kept
    kOlder,       // not newer than what was known: dropped (duplicates, reordering)
    kClockAhead,  // dated further in the future than the skew allows: kept, aged by the offset
  };
  // A state whose position held at `time` (sender's clock), heard at `now`. `withCommand`:
  // the state's velocity is the command the sender holds for one cycle from `time`.
  Heard hear(const AgentState& state, double time, double now, bool withCommand = true);

  // Every agent heard of but `except` ids [first, first + count), as of `now`: positions moved
  // by their command for at most one cycle, velocity zero once that cycle is over, and
  // `uncertainty` what the disc may have grown since (docs/realtime.md). Ordered by id.
  const std::vector<AgentState>& view(double now, std::int32_t first = -1, std::int32_t count = 0);
  // The run's loss verdict on `id` at `now` (membership/wall_membership.h): its robot has stopped,
  // so its disc stops growing: from now on it is what it was at `now`, whatever else is heard of
  // it. `where`: the robot's true position, when the verdict says it (the real-time world's
  // does): it stands there, a disc of its own size. Without it, an id never heard of is ignored.
  void lose(std::int32_t id, double now, std::optional<Vec2> where = std::nullopt);
  // The age (now - time, at least 0) of each state in the last view, in its order.
  const std::vector<double>& ages() const { return ages_; }
  // The largest uncertainty in the last view.
  double largestUncertainty() const { return largest_; }
  std::size_t size() const { return heard_.size(); }

 private:
  struct Entry {
    AgentState state;
    double time = 0.0;
    bool withCommand = true;
    double offset = 0.0;   // how far its clock ran ahead, beyond the skew bound
    double lostAt = -1.0;  // the loss verdict's time; negative: not lost
  };
  AgingRule rule_;
  std::map<std::int32_t, Entry> heard_;
  std::vector<AgentState> view_;
  std::vector<double> ages_;
  double largest_ = 0.0;
};

}  // namespace corca
