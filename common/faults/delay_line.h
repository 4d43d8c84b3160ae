// The in-step network of issue 22 (item 2, "In steps, inside the bus"): per receiver, the
// copies of messages on their way, keyed by the step at which each is delivered. A message sent
// in step k with fate F is delivered at FaultModel::deliveryStep(k, delay) for each copy, or
// never when F lost it. What a receiver is handed at a step is ordered by (delivery step, sender,
// sent step, copy), never by the order of send() calls, so runtimes that send the same messages
// in another order deliver the same. Generic over the message: one line per channel.
#pragma once

#include <cstdint>
#include <map>
#include <tuple>
#include <vector>

#include "common/faults/fault_model.h"

namespace corca::faults {

template <typename M>
class DelayLine {
 public:
  struct Arrival {
    std::int64_t deliveryStep = 0;
    std::int32_t sender = 0;
    std::int64_t sentStep = 0;
    int copy = 0;  // 1: the second copy of a duplicated message
    M message;
  };

  explicit DelayLine(double dt) : dt_(dt) {}

  // Queues every copy `fate` gives the message `sender` sent `receiver` in step `sentStep`.
  void send(std::int32_t sender, std::int32_t receiver, std::int64_t sentStep, const Fate& fate,
            const M& message) {
    auto& line = lines_[receiver];
    for (int c = 0; c < fate.copies; ++c) {
      const std::int64_t at =
          FaultModel::deliveryStep(sentStep, fate.delayS[static_cast<std::size_t>(c)], dt_);
      line.insert_or_assign(Key{at, sender, sentStep, c}, message);
    }
  }

  // Moves the messages to `receiver` due at or before `step` to the end of `out`, in order.
  void take(std::int32_t receiver, std::int64_t step, std::vector<Arrival>& out) {
    const auto it = lines_.find(receiver);
    if (it == lines_.end()) return;
    auto& line = it->second;
    auto m = line.begin();
    for (; m != line.end() && std::get<0>(m->first) <= step; ++m) {
      const auto& [at, sender, sent, copy] = m->first;
      out.push_back(Arrival{at, sender, sent, copy, std::move(m->second)});
    }
    line.erase(line.begin(), m);
  }

  // Copies on their way to `receiver`.
  std::size_t pending(std::int32_t receiver) const {
    const auto it = lines_.find(receiver);
    return it == lines_.end() ? 0 : it->second.size();
  }

 private:
  using Key = std::tuple<std::int64_t, std::int32_t, std::int64_t, int>;
  double dt_;
  std::map<std::int32_t, std::map<Key, M>> lines_;
};

}  // namespace corca::faults
