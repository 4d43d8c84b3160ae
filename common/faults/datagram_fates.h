// The wall-clock side of issue 22 item 2 ("In wall-clock time, inside the DDS transport"): the
// fate of every datagram one agent process receives from another, and the copies on their way.
// The n-th datagram on the link sender -> receiver gets FaultModel::fate(sender, receiver, n, t):
// the per-link counter takes the place of the step, so the draws are keyed by (seed, sender,
// receiver, n) and a run that sends the same datagrams draws the same fates; t (run time, s)
// is the partitions' clock. Pure: the transport (dds/fault_transport.h) owns the clock and the
// thread that delivers what falls due.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <tuple>
#include <utility>
#include <vector>

#include "common/faults/fault_model.h"

namespace corca::faults {

// What the fates did, summed over every faulted datagram.
struct FaultTally {
  std::int64_t datagrams = 0;   // faulted: from another agent process, user traffic
  std::int64_t lost = 0;        // by loss, bursts or a partition
  std::int64_t duplicated = 0;  // delivered twice
  double delaySumS = 0.0;       // over the copies delivered
  std::int64_t copies = 0;
  double lossRate() const {
    return datagrams > 0 ? static_cast<double>(lost) / static_cast<double>(datagrams) : 0.0;
  }
  double meanDelayS() const { return copies > 0 ? delaySumS / static_cast<double>(copies) : 0.0; }
};

class DatagramFates {
 public:
  explicit DatagramFates(FaultSpec spec) : model_(std::move(spec)) {}

  const FaultSpec& spec() const { return model_.spec(); }

  // The fate of the next datagram `sender` sends `receiver`, received at run time `timeS`.
  Fate next(std::int32_t sender, std::int32_t receiver, double timeS);

  // Datagrams seen on the link so far.
  std::int64_t count(std::int32_t sender, std::int32_t receiver) const {
    const auto it = counts_.find({sender, receiver});
    return it == counts_.end() ? 0 : it->second;
  }
  const FaultTally& tally() const { return tally_; }

 private:
  FaultModel model_;
  std::map<std::pair<std::int32_t, std::int32_t>, std::int64_t> counts_;
  FaultTally tally_;
};

// Copies waiting for their time: handed out in the order (due time, order of push), so that a
// fixed latency keeps the order datagrams came in and jitter reorders them as it draws.
template <typename M>
class DueQueue {
 public:
  void push(double dueS, M message) { queue_.emplace(Key{dueS, pushed_++}, std::move(message)); }

  // When the earliest copy falls due; none when the queue is empty.
  std::optional<double> nextDue() const {
    if (queue_.empty()) return std::nullopt;
    return std::get<0>(queue_.begin()->first);
  }

  // Moves the copies due at or before `nowS` to the end of `out`, in order.
  void take(double nowS, std::vector<M>& out) {
    auto it = queue_.begin();
    for (; it != queue_.end() && std::get<0>(it->first) <= nowS; ++it)
      out.push_back(std::move(it->second));
    queue_.erase(queue_.begin(), it);
  }

  // Drops every copy `drop` says to (a closed channel's); returns how many.
  template <typename Pred>
  std::size_t dropIf(Pred drop) {
    std::size_t dropped = 0;
    for (auto it = queue_.begin(); it != queue_.end();) {
      if (drop(it->second)) {
        it = queue_.erase(it);
        ++dropped;
      } else {
        ++it;
      }
    }
    return dropped;
  }

  std::size_t size() const { return queue_.size(); }

 private:
  using Key = std::tuple<double, std::uint64_t>;
  std::map<Key, M> queue_;
  std::uint64_t pushed_ = 0;
};

}  // namespace corca::faults
