// An agent process's rules for following the sim host's ticks (docs/dds-runtime.md): which tick
// it starts at (step 0, or after a restart the first that names it as its block's host), when a
// tick is the one it waits for, how many neighbour bundles it must wait for, and the refusals
// that end the process (no sim host, the sim host vanished or ahead, the block handed to another
// process, a duplicate never taken back). Fed with the ticks' layout, whether the tick topic is
// matched, and the time as a number; the process reads DDS and acts on the answers.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/membership/peer.h"

namespace corca::membership {

// What a tick says about the run's layout.
struct TickView {
  std::int64_t step = 0;
  bool stop = false;
  std::vector<std::int32_t> firsts;  // each live block's first agent
  std::vector<PeerId> hosts;         // and the peer hosting it
  std::vector<std::int32_t> due;     // how many bundles of the step are addressed to it
};

// An agent process's refusal to host a block the plan does not have.
std::string notInPlanText(std::int32_t first, std::int32_t count, std::int32_t agents);

class TickFollower {
 public:
  // The block first .. first + count - 1, hosted by `self`; `wait` bounds every wait for a tick.
  TickFollower(std::int32_t first, std::int32_t count, PeerId self, int domain, Time wait);

  // A wait for a tick starts at `now`; whether the sim host was seen counts from here.
  void beginWait(Time now) {
    deadline_ = now + wait_;
    simHostSeen_ = false;
  }

  // Waiting for the first tick: whether this one is it (a stop ends the wait too).
  bool startsAt(const TickView& tick);
  // The refusal once the wait for the first tick has run out by `now`.
  std::optional<std::string> firstTickOverdue(Time now) const;

  enum class Next { kSkip, kTake, kAhead };
  // Waiting for the tick of `step`.
  Next next(const TickView& tick, std::int64_t step) const;
  std::string aheadText(const TickView& tick, std::int64_t step) const;
  // The refusal when the sim host is gone (it was matched, and is not now) or the wait for the
  // tick of `step` has run out by `now`.
  std::optional<std::string> tickOverdue(Time now, std::int64_t step, bool simHostMatched);

  // How many bundles of the tick's step are due to this block, or the refusal when the tick
  // does not list the block as hosted here.
  struct Due {
    std::int32_t count = 0;
    std::optional<std::string> refusal;
  };
  Due due(const TickView& tick) const;
  // The refusal when the wait for the bundles due at `step` has run out by `now`.
  std::optional<std::string> bundlesOverdue(Time now, std::int64_t step, std::size_t arrived,
                                            std::int32_t due) const;

 private:
  int entryOf(const TickView& tick) const;
  bool hostedHere(const TickView& tick, int entry) const;
  std::string refusal(const std::string& what) const;

  std::int32_t first_;
  std::int32_t count_;
  PeerId self_;
  int domain_;
  Time wait_;
  Time deadline_ = 0;
  bool running_ = false;  // a tick past step 0 was seen while waiting for the first
  bool simHostSeen_ = false;
};

}  // namespace corca::membership
