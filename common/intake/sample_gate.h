// The check every incoming neighbour state passes before an agent or the sim host uses it
// (issue 24, item 3): a sample on the bus may come from a broken, careless or hostile peer, and
// one NaN or teleported position handed to ORCA or the referee would poison a whole run.
//
// A state is rejected (dropped and counted, the caller logs the first of each sender) when its
// agent is not one of the block it speaks for, a field is not finite, its position is off the
// map, or it lies further from the agent's last accepted position than its maximum speed allows
// in the time between their stamps (the sender's clock). A state stamped no later than the
// newest accepted one of its agent is stale, not hostile: discarded with its own counter (delays
// and reordering produce them on purpose). A robot whose pose really jumped (an odometry reset)
// is taken at its new place after kReanchorSamples consistent states there, as the robot's own
// pose filter does.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/geometry/vec2.h"
#include "common/map/grid.h"
#include "common/protocol/messages.h"

namespace corca::intake {

struct GateBounds {
  double width = 0.0;   // the map's extent, m: positions lie in [0, width] x [0, height]
  double height = 0.0;  // (within `slack`)
  double maxSpeed = 1.0;
  // Metres allowed beyond max speed x elapsed time and beyond the map's edge: rounding in
  // lock-step; pose noise and the clock-skew bound on the wall clock.
  double slack = 1e-6;
};

// The map's extent and a fleet's top speed. Lock-step states move exactly by velocity x dt, so
// rounding is all the slack they need.
GateBounds boundsOf(const Grid& grid, double maxSpeed, double slack = 1e-6);

// The agents a bundle speaks for: [first, first + count).
struct SenderBlock {
  std::int32_t first = 0;
  std::int32_t count = 0;
};

enum class Admission { kAccepted, kStale, kRejected };

struct GateAnswer {
  Admission admission = Admission::kAccepted;
  std::string reason;            // for kRejected: "agent 7 is not one of agents 0-3", ...
  bool firstFromSender = false;  // kRejected: the first rejection of this sender's samples
};

class SampleGate {
 public:
  static constexpr int kReanchorSamples = 10;

  SampleGate(GateBounds bounds, std::size_t agents);

  // `sentAt`: the state's stamp on the sender's clock (s).
  GateAnswer admit(const AgentState& state, double sentAt, const SenderBlock& sender);

  std::int64_t rejected() const { return rejected_; }
  std::int64_t stale() const { return stale_; }

 private:
  struct Track {
    std::optional<Vec2> position;  // last accepted
    double sentAt = 0.0;
    Vec2 candidate = Vec2::Zero();  // where a jumped agent has been seen since
    double candidateAt = 0.0;
    int candidateCount = 0;
  };
  GateAnswer reject(std::int32_t senderFirst, std::string reason);
  bool reachable(const Vec2& from, double fromAt, const Vec2& to, double toAt) const;

  GateBounds bounds_;
  std::vector<Track> tracks_;
  std::vector<std::int32_t> warnedSenders_;  // sorted
  std::int64_t rejected_ = 0;
  std::int64_t stale_ = 0;
};

}  // namespace corca::intake
