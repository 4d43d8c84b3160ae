// The seeded draws of the fault models: the fate of one message from `sender` to `receiver` sent
// in step k. Every draw is keyed by (seed, sender, receiver, step, what is drawn), never by the
// order of the questions, so the in-process bus, the lock-step DDS bus and a transport that
// faults in wall-clock time draw the same fates for the same messages.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <utility>

#include "common/faults/fault_spec.h"

namespace corca::faults {

struct Fate {
  int copies = 1;                  // 0: lost; 2: duplicated
  std::array<double, 2> delayS{};  // of each copy, on top of the bus's one step
  bool lost() const { return copies == 0; }
};

class FaultModel {
 public:
  explicit FaultModel(FaultSpec spec);

  const FaultSpec& spec() const { return spec_; }

  // The fate of the message `sender` sends `receiver` in step `step`, at time `timeS` (the
  // partitions' clock: the step's time in steps, the wall clock in real time).
  Fate fate(std::int32_t sender, std::int32_t receiver, std::int64_t step, double timeS);

  // The step at which a message of step `sentStep` delayed by `delayS` is delivered: k + 1 +
  // floor(delay / dt), so that 0 s is the fault-free bus (sent at k, seen at k + 1) and a message
  // arriving between two decisions is seen at the next one.
  static std::int64_t deliveryStep(std::int64_t sentStep, double delayS, double dt);

 private:
  double unit(std::int32_t sender, std::int32_t receiver, std::int64_t step,
              std::uint64_t what) const;
  double delay(const LinkFaults& f, std::int32_t sender, std::int32_t receiver, std::int64_t step,
               int copy) const;
  bool inBurst(const LinkFaults& f, std::int32_t sender, std::int32_t receiver, std::int64_t step);

  FaultSpec spec_;
  // The Gilbert-Elliott state of each link at the last step asked, so that walking the chain
  // forward costs one draw per step; a question about an earlier step walks it again from 0.
  struct Chain {
    std::int64_t step = -1;
    bool bad = false;
  };
  std::map<std::pair<std::int32_t, std::int32_t>, Chain> chains_;
};

}  // namespace corca::faults
