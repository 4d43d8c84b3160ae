// The texts a run ends with when membership ends it (stop_reason and stop_detail of the result),
// in one place so that the unit tests and the real-process tests assert the same words.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "common/membership/peer.h"

namespace corca::membership {

struct Timing {
  Time settle = 1.0;       // a late block's peer must have been gone this long to be lost
  Time wait = 10.0;        // a step may take this long before the run ends with agent_timeout
  std::string unit = "s";  // how verdict texts name the unit of `wait`
};

// A run ended by membership, not by the monitor's rules: stop_reason, stop_detail, and every
// agent lost by then (sorted).
struct Verdict {
  std::string reason;
  std::string detail;
  std::vector<std::int32_t> lost;
};

// agent_lost: "agent 3 vanished (DDS lease expired)".
Verdict lostVerdict(const std::vector<std::int32_t>& lostNow,
                    const std::vector<std::int32_t>& lost);
// agent_timeout: "agents 2-3 sent no state for step 7 within 2.5 s".
Verdict timeoutVerdict(const std::vector<std::int32_t>& missing, std::int64_t step,
                       const Timing& timing, const std::vector<std::int32_t>& lost);
// interrupted: "the sim host was stopped".
Verdict interruptedVerdict(const std::vector<std::int32_t>& lost);
// arrived_except_lost: "agent 3 lost; the rest arrived".
Verdict arrivedExceptLostVerdict(const std::vector<std::int32_t>& lost);

}  // namespace corca::membership
