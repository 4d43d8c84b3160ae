// Who must hear what an agent publishes, for a bus that cannot broadcast (the DDS runtime,
// docs/dds-runtime.md). The local bus delivers a state to every agent within the observation
// range at the next step, and a corridor token to every agent whose plan crosses that corridor.
// A sender over DDS does not know where the others are now, only where they were one step ago
// (the sim host's tick) and that nobody moves more than maxSpeed * dt in a step, so it addresses
// everyone who was within range + maxSpeed * dt + slack. That is a superset of what the local bus
// delivers; receivers keep exactly the local bus's set, so the decision sees the same messages.
#pragma once

#include <cstdint>
#include <vector>

#include "common/config/params.h"
#include "common/geometry/vec2.h"
#include "common/plan/fleet_plan.h"
#include "common/protocol/corridor_token.h"
#include "common/protocol/fallback_messages.h"

namespace corca {

// A set of agent ids as a bit mask, 64 agents per word: what a bundle carries on the wire.
class AgentSet {
 public:
  explicit AgentSet(std::size_t agents = 0) : words_((agents + 63) / 64, 0) {}
  static AgentSet fromWords(std::vector<std::uint64_t> words);

  void insert(std::int32_t id);
  void erase(std::int32_t first, std::int32_t count);
  bool contains(std::int32_t id) const;
  // Whether any id in first .. first + count - 1 is in the set.
  bool intersects(std::int32_t first, std::int32_t count) const;
  bool empty() const;
  const std::vector<std::uint64_t>& words() const { return words_; }

 private:
  std::vector<std::uint64_t> words_;
};

class AddressBook {
 public:
  AddressBook(const Params& params, const FleetPlan& plan);

  // Adds to `out` everyone who must receive `state` (published after the step following
  // `lastPositions`, the positions of every agent one step earlier) and, if set, its token.
  void address(const Vec2& position, const CorridorToken* token,
               const std::vector<Vec2>& lastPositions, AgentSet& out) const;

  // The same for a sender that knows the others' positions only roughly (the wall-clock loop,
  // docs/realtime.md): agent j is addressed when within reach() + slack[j] of `position`.
  void addressWithin(const Vec2& position, const CorridorToken* token,
                     const std::vector<Vec2>& positions, const std::vector<double>& slack,
                     AgentSet& out) const;

  // Adds the recipients of the outbox's addressed messages (the -MAPF joins, plans and
  // progress); its requests are range-delivered and covered by address().
  static void addRecipients(const FallbackOutbox& outbox, AgentSet& out);

  double reach() const { return reach_; }
  // Agents whose plan crosses the corridor (they may ask for its tokens).
  const std::vector<std::int32_t>& corridorUsers(int corridor) const;

 private:
  double reach_;
  std::vector<std::vector<std::int32_t>> users_;  // per corridor id
};

}  // namespace corca
