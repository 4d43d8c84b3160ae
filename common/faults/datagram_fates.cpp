#include "common/faults/datagram_fates.h"

namespace corca::faults {

Fate DatagramFates::next(std::int32_t sender, std::int32_t receiver, double timeS) {
  std::int64_t& n = counts_[{sender, receiver}];
  const Fate fate = model_.fate(sender, receiver, n++, timeS);
  ++tally_.datagrams;
  if (fate.lost()) ++tally_.lost;
  if (fate.copies == 2) ++tally_.duplicated;
  for (std::size_t c = 0; c < static_cast<std::size_t>(fate.copies); ++c) {
    tally_.delaySumS += fate.delayS[c];
    ++tally_.copies;
  }
  return fate;
}

}  // namespace corca::faults
