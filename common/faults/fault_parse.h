// The text form of a FaultSpec, as `--fault` takes it and RunResult echoes it:
//
//   spec     := "none" | token ("," token)*
//   token    := [S ">" R ":"] key "=" value      a prefix S>R sets the key for that directed
//                                               link only; it keeps the global value of the rest
//   latency=DURATION           fixed delay
//   jitter=DURATION            uniform extra delay in [0, DURATION)
//   tail=DURATION[/SHAPE]      Pareto (Lomax) extra delay of that scale, shape 2 by default
//   loss=PROB                  independent loss
//   burst=PROB/PROB[/PROB]     Gilbert-Elliott: good->bad and bad->good per step, loss while
//                              bad (1 by default)
//   dup=PROB                   a second copy
//   reorder=PROB/DURATION      held back by DURATION more
//   partition=TIME-TIME/AGENTS the agents AGENTS (N or N-M joined by "+") and the rest cannot
//                              hear each other during [start, end); for every link only
//   seed=N                     the draws' seed; for every link only
//   DURATION, TIME := number "ms" | number "s"      PROB := number in [0, 1] | number "%"
//
// e.g. `latency=100ms,jitter=30ms,loss=5%` or `burst=1%/25%,2>7:latency=500ms`.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

#include "common/faults/fault_spec.h"

namespace corca::faults {

// A spec that does not parse: the message names the offending token.
class FaultSpecError : public std::invalid_argument {
 public:
  FaultSpecError(const std::string& token, const std::string& why)
      : std::invalid_argument("fault token '" + token + "': " + why) {}
};

FaultSpec parseFaultSpec(std::string_view text);

// The canonical text of `spec`: parseFaultSpec(describe(s)) == s, and "none" for no faults.
std::string describe(const FaultSpec& spec);

}  // namespace corca::faults
