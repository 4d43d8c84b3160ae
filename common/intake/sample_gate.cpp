#include "common/intake/sample_gate.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace corca::intake {
namespace {

bool finiteVec(const Vec2& v) {
  return std::isfinite(v.x()) && std::isfinite(v.y());
}

std::string range(const SenderBlock& b) {
  if (b.count <= 1) return "agent " + std::to_string(b.first);
  return "agents " + std::to_string(b.first) + "-" + std::to_string(b.first + b.count - 1);
}

}  // namespace

GateBounds boundsOf(const Grid& grid, double maxSpeed, double slack) {
  return GateBounds{grid.width() * grid.cellSize(), grid.height() * grid.cellSize(), maxSpeed,
                    slack};
}

SampleGate::SampleGate(GateBounds bounds, std::size_t agents) : bounds_(bounds), tracks_(agents) {}

GateAnswer SampleGate::reject(std::int32_t senderFirst, std::string reason) {
  ++rejected_;
  GateAnswer answer{Admission::kRejected, std::move(reason), false};
  const auto at = std::lower_bound(warnedSenders_.begin(), warnedSenders_.end(), senderFirst);
  if (at == warnedSenders_.end() || *at != senderFirst) {
    warnedSenders_.insert(at, senderFirst);
    answer.firstFromSender = true;
  }
  return answer;
}

bool SampleGate::reachable(const Vec2& from, double fromAt, const Vec2& to, double toAt) const {
  return (to - from).norm() <= bounds_.maxSpeed * (toAt - fromAt) + bounds_.slack;
}

GateAnswer SampleGate::admit(const AgentState& s, double sentAt, const SenderBlock& sender) {
  const std::string who = "agent " + std::to_string(s.id);
  if (s.id < sender.first || s.id >= sender.first + sender.count ||
      static_cast<std::size_t>(s.id) >= tracks_.size())
    return reject(sender.first, who + " is not one of " + range(sender) + " it came from");
  if (!std::isfinite(sentAt) || !finiteVec(s.position) || !finiteVec(s.velocity) ||
      !finiteVec(s.preferredVelocity) || !finiteVec(s.waypoint))
    return reject(sender.first, who + ": a field is not a finite number");
  const double x = s.position.x(), y = s.position.y();
  if (x < -bounds_.slack || y < -bounds_.slack || x > bounds_.width + bounds_.slack ||
      y > bounds_.height + bounds_.slack)
    return reject(sender.first, who + ": position off the map");
  Track& t = tracks_[static_cast<std::size_t>(s.id)];
  if (t.position && sentAt <= t.sentAt) {
    ++stale_;
    return {Admission::kStale, "", false};
  }
  if (t.position && !reachable(*t.position, t.sentAt, s.position, sentAt)) {
    // A run of states consistent with each other at the new place re-anchors the agent.
    if (t.candidateCount > 0 && sentAt > t.candidateAt &&
        reachable(t.candidate, t.candidateAt, s.position, sentAt))
      ++t.candidateCount;
    else
      t.candidateCount = 1;
    t.candidate = s.position;
    t.candidateAt = sentAt;
    if (t.candidateCount < kReanchorSamples) {
      char text[160];
      std::snprintf(text, sizeof text, ": %.2f m from where it was %.2f s before (at most %.2f m)",
                    (s.position - *t.position).norm(), sentAt - t.sentAt,
                    bounds_.maxSpeed * (sentAt - t.sentAt) + bounds_.slack);
      return reject(sender.first, who + text);
    }
  }
  t.position = s.position;
  t.sentAt = sentAt;
  t.candidateCount = 0;
  return {};
}

}  // namespace corca::intake
