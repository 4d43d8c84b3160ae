#include "common/membership/verdicts.h"

#include <sstream>

#include "common/membership/id_list.h"

namespace corca::membership {

Verdict lostVerdict(const std::vector<std::int32_t>& lostNow,
                    const std::vector<std::int32_t>& lost) {
  return {"agent_lost", idList(lostNow) + " vanished (DDS lease expired)", lost};
}

Verdict timeoutVerdict(const std::vector<std::int32_t>& missing, std::int64_t step,
                       const Timing& timing, const std::vector<std::int32_t>& lost) {
  std::ostringstream wait;  // six significant digits, as printf's %g
  wait << timing.wait;
  return {"agent_timeout",
          idList(missing) + " sent no state for step " + std::to_string(step) + " within " +
              wait.str() + " " + timing.unit,
          lost};
}

Verdict interruptedVerdict(const std::vector<std::int32_t>& lost) {
  return {"interrupted", "the sim host was stopped", lost};
}

Verdict arrivedExceptLostVerdict(const std::vector<std::int32_t>& lost) {
  return {"arrived_except_lost", idList(lost) + " lost; the rest arrived", lost};
}

}  // namespace corca::membership
