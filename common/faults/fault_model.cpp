#include "common/faults/fault_model.h"

#include <algorithm>
#include <cmath>

#include "common/random/splitmix64.h"

namespace corca::faults {
namespace {

// What a draw is for: each gets its own stream of the (sender, receiver, step) key.
enum Draw : std::uint64_t {
  kLoss = 1,
  kBurstLoss,
  kChain,
  kDuplicate,
  kJitter,       // + copy
  kTail = 8,     // + copy
  kReorder = 12  // + copy
};

std::uint64_t mix(std::uint64_t key, std::uint64_t part) {
  return SplitMix64(key ^ part).next();
}

}  // namespace

bool LinkFaults::none() const {
  return latency == Latency{} && loss == Loss{} && duplicate == 0.0 && reorder == 0.0;
}

bool Partition::cuts(std::int32_t a, std::int32_t b, double t) const {
  if (t < startS || t >= endS) return false;
  return std::binary_search(side.begin(), side.end(), a) !=
         std::binary_search(side.begin(), side.end(), b);
}

bool FaultSpec::none() const {
  return all.none() && partitions.empty() &&
         std::all_of(links.begin(), links.end(), [](const auto& l) { return l.second.none(); });
}

const LinkFaults& FaultSpec::link(std::int32_t sender, std::int32_t receiver) const {
  const auto it = links.find({sender, receiver});
  return it == links.end() ? all : it->second;
}

FaultModel::FaultModel(FaultSpec spec) : spec_(std::move(spec)) {}

double FaultModel::unit(std::int32_t sender, std::int32_t receiver, std::int64_t step,
                        std::uint64_t what) const {
  std::uint64_t key = mix(spec_.seed, static_cast<std::uint32_t>(sender));
  key = mix(key, static_cast<std::uint32_t>(receiver));
  key = mix(key, static_cast<std::uint64_t>(step));
  key = mix(key, what);
  return static_cast<double>(key >> 11) * 0x1.0p-53;
}

bool FaultModel::inBurst(const LinkFaults& f, std::int32_t sender, std::int32_t receiver,
                         std::int64_t step) {
  Chain& chain = chains_[{sender, receiver}];
  if (step < chain.step) chain = Chain{};
  for (std::int64_t k = chain.step + 1; k <= step; ++k) {
    const double u = unit(sender, receiver, k, kChain);
    chain.bad = chain.bad ? !(u < f.loss.badToGood) : u < f.loss.goodToBad;
  }
  chain.step = std::max(chain.step, step);
  return chain.bad;
}

double FaultModel::delay(const LinkFaults& f, std::int32_t sender, std::int32_t receiver,
                         std::int64_t step, int copy) const {
  const auto c = static_cast<std::uint64_t>(copy);
  const Latency& l = f.latency;
  double d = l.fixedS;
  if (l.jitterS > 0.0) d += l.jitterS * unit(sender, receiver, step, kJitter + c);
  if (l.tailScaleS > 0.0) {
    // Lomax (Pareto II): P(extra > x) = (1 + x / scale)^-shape.
    const double u = unit(sender, receiver, step, kTail + c);
    d += l.tailScaleS * (std::pow(1.0 - u, -1.0 / l.tailShape) - 1.0);
  }
  if (f.reorder > 0.0 && unit(sender, receiver, step, kReorder + c) < f.reorder) d += f.reorderS;
  return d;
}

Fate FaultModel::fate(std::int32_t sender, std::int32_t receiver, std::int64_t step, double timeS) {
  for (const Partition& p : spec_.partitions)
    if (p.cuts(sender, receiver, timeS)) return Fate{0, {}};
  const LinkFaults& f = spec_.link(sender, receiver);
  if (f.none()) return Fate{};
  if (f.loss.p > 0.0 && unit(sender, receiver, step, kLoss) < f.loss.p) return Fate{0, {}};
  if (f.loss.bursty() && inBurst(f, sender, receiver, step) &&
      unit(sender, receiver, step, kBurstLoss) < f.loss.lossInBad)
    return Fate{0, {}};
  Fate fate;
  fate.copies = f.duplicate > 0.0 && unit(sender, receiver, step, kDuplicate) < f.duplicate ? 2 : 1;
  for (int c = 0; c < fate.copies; ++c)
    fate.delayS[static_cast<std::size_t>(c)] = delay(f, sender, receiver, step, c);
  return fate;
}

std::int64_t FaultModel::deliveryStep(std::int64_t sentStep, double delayS, double dt) {
  // The small allowance keeps 0.3 s at dt 0.1 three steps late, not two, despite rounding.
  return sentStep + 1 + static_cast<std::int64_t>(std::floor(delayS / dt + 1e-9));
}

}  // namespace corca::faults
