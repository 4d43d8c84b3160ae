// What a lossy, slow network does to agent-to-agent messages: the parameters of the fault
// models of issue 22 (latency with jitter and a heavy tail, independent and bursty loss,
// duplication, reordering, partitions), for every link or for one directed link. Values only:
// parsing is in fault_parse.h, the seeded draws in fault_model.h.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace corca::faults {

// The delay of one message: fixed + uniform[0, jitter) + a Pareto tail of the given scale and
// shape (heavier for smaller shapes; none while scale is 0).
struct Latency {
  double fixedS = 0.0;
  double jitterS = 0.0;
  double tailScaleS = 0.0;
  double tailShape = 2.0;
  bool operator==(const Latency&) const = default;
};

// Independent loss with probability `p`, and on top of it Gilbert-Elliott bursts: a two-state
// chain per link that moves good -> bad with `goodToBad` and bad -> good with `badToGood` each
// step, losing every message sent in the bad state with `lossInBad`.
struct Loss {
  double p = 0.0;
  double goodToBad = 0.0;
  double badToGood = 1.0;
  double lossInBad = 1.0;
  bool bursty() const { return goodToBad > 0.0; }
  bool operator==(const Loss&) const = default;
};

struct LinkFaults {
  Latency latency;
  Loss loss;
  double duplicate = 0.0;  // a second copy, with a delay of its own
  double reorder = 0.0;    // the message is held back by `reorderS` more than its latency
  double reorderS = 0.0;
  bool none() const;
  bool operator==(const LinkFaults&) const = default;
};

// During [startS, endS) the agents of `side` and the others cannot hear each other.
struct Partition {
  double startS = 0.0;
  double endS = 0.0;
  std::vector<std::int32_t> side;  // sorted, unique
  bool cuts(std::int32_t a, std::int32_t b, double t) const;
  bool operator==(const Partition&) const = default;
};

struct FaultSpec {
  std::uint64_t seed = 1;
  LinkFaults all;
  std::map<std::pair<std::int32_t, std::int32_t>, LinkFaults> links;  // (sender, receiver)
  std::vector<Partition> partitions;

  // No fault anywhere: the bus of a fault-free run.
  bool none() const;
  const LinkFaults& link(std::int32_t sender, std::int32_t receiver) const;
  bool operator==(const FaultSpec&) const = default;
};

}  // namespace corca::faults
