#include "common/membership/tick_follower.h"

#include "common/membership/id_list.h"

namespace corca::membership {

std::string notInPlanText(std::int32_t first, std::int32_t count, std::int32_t agents) {
  return blockName(first, count) + ": not in the plan, which has " + std::to_string(agents) +
         " agents (0-" + std::to_string(agents - 1) + ")";
}

TickFollower::TickFollower(std::int32_t first, std::int32_t count, PeerId self, int domain,
                           Time wait)
    : first_(first), count_(count), self_(self), domain_(domain), wait_(wait) {}

std::string TickFollower::refusal(const std::string& what) const {
  return blockName(first_, count_) + ": " + what;
}

int TickFollower::entryOf(const TickView& tick) const {
  for (std::size_t p = 0; p < tick.firsts.size(); ++p)
    if (tick.firsts[p] == first_) return static_cast<int>(p);
  return -1;
}

bool TickFollower::hostedHere(const TickView& tick, int entry) const {
  return entry >= 0 && static_cast<std::size_t>(entry) < tick.hosts.size() &&
         tick.hosts[static_cast<std::size_t>(entry)] == self_;
}

// Until the sim host takes a restarted process back, ticks name the process it replaces (or
// none, once that one is lost).
bool TickFollower::startsAt(const TickView& tick) {
  if (tick.stop || hostedHere(tick, entryOf(tick))) return true;
  running_ = running_ || tick.step > 0;
  return false;
}

std::optional<std::string> TickFollower::firstTickOverdue(Time now) const {
  if (now <= deadline_) return std::nullopt;
  if (running_)
    return refusal("the run is under way and the sim host has not taken " +
                   blockName(first_, count_) +
                   " back (another process still hosts them: a duplicate, or one whose lease has "
                   "not run out yet)");
  return refusal("no tick for step 0 within the wait (no sim host on DDS domain " +
                 std::to_string(domain_) + "?)");
}

TickFollower::Next TickFollower::next(const TickView& tick, std::int64_t step) const {
  if (tick.stop || tick.step == step) return Next::kTake;
  return tick.step > step ? Next::kAhead : Next::kSkip;
}

std::string TickFollower::aheadText(const TickView& tick, std::int64_t step) const {
  return refusal("the sim host is ahead (tick " + std::to_string(tick.step) + ", expected " +
                 std::to_string(step) + ")");
}

std::optional<std::string> TickFollower::tickOverdue(Time now, std::int64_t step,
                                                     bool simHostMatched) {
  if (simHostMatched) simHostSeen_ = true;
  if (simHostSeen_ && !simHostMatched) return refusal("the sim host vanished");
  if (now <= deadline_) return std::nullopt;
  return refusal(simHostSeen_ ? "no tick for step " + std::to_string(step) + " within the wait"
                              : "no sim host on DDS domain " + std::to_string(domain_));
}

TickFollower::Due TickFollower::due(const TickView& tick) const {
  const int entry = entryOf(tick);
  if (entry < 0) return {0, refusal("the sim host does not know this process")};
  if (!hostedHere(tick, entry))
    return {0, refusal("the sim host handed these agents to another process (a restart of this "
                       "one?)")};
  const auto at = static_cast<std::size_t>(entry);
  return {at < tick.due.size() ? tick.due[at] : 0, std::nullopt};
}

std::optional<std::string> TickFollower::bundlesOverdue(Time now, std::int64_t step,
                                                        std::size_t arrived,
                                                        std::int32_t due) const {
  if (now <= deadline_) return std::nullopt;
  return refusal("step " + std::to_string(step) + ": " + std::to_string(arrived) + " of " +
                 std::to_string(due) + " neighbour bundles arrived within the wait");
}

}  // namespace corca::membership
