#include "dds/convert.h"

#include <algorithm>

namespace corca::dds {

idl::AgentState toIdl(const AgentState& s, std::uint8_t fallbackPhase) {
  idl::AgentState o;
  o.id(s.id);
  o.step(s.step);
  o.position_x(s.position.x());
  o.position_y(s.position.y());
  o.velocity_x(s.velocity.x());
  o.velocity_y(s.velocity.y());
  o.preferred_x(s.preferredVelocity.x());
  o.preferred_y(s.preferredVelocity.y());
  o.waypoint_x(s.waypoint.x());
  o.waypoint_y(s.waypoint.y());
  o.mode(static_cast<std::uint8_t>(s.mode));
  o.waiting_corridor(s.waitingCorridor);
  o.waiting_direction(static_cast<std::uint8_t>(s.waitingDirection));
  o.stalled(s.stalled);
  o.queueing(s.queueing);
  o.fallback_group(s.fallbackGroup);
  o.fallback_phase(fallbackPhase);
  return o;
}

AgentState fromIdl(const idl::AgentState& s) {
  AgentState o;
  o.id = s.id();
  o.step = s.step();
  o.position = Vec2(s.position_x(), s.position_y());
  o.velocity = Vec2(s.velocity_x(), s.velocity_y());
  o.preferredVelocity = Vec2(s.preferred_x(), s.preferred_y());
  o.waypoint = Vec2(s.waypoint_x(), s.waypoint_y());
  o.mode = static_cast<AgentMode>(s.mode());
  o.waitingCorridor = s.waiting_corridor();
  o.waitingDirection = static_cast<std::int8_t>(s.waiting_direction());
  o.stalled = s.stalled();
  o.queueing = s.queueing();
  o.fallbackGroup = s.fallback_group();
  return o;
}

idl::CorridorToken toIdl(const CorridorToken& t, std::int64_t sentStep) {
  idl::CorridorToken o;
  o.agent(t.agent);
  o.corridor(t.corridor);
  o.direction(static_cast<std::uint8_t>(t.direction));
  o.claim_step(t.claimStep);
  o.status(static_cast<std::uint8_t>(t.status));
  o.sent_step(sentStep);
  o.reach(t.reach);
  o.stops(t.stops);
  return o;
}

CorridorToken fromIdl(const idl::CorridorToken& t) {
  CorridorToken o;
  o.agent = t.agent();
  o.corridor = t.corridor();
  o.direction = static_cast<std::int8_t>(t.direction());
  o.claimStep = t.claim_step();
  o.status = static_cast<TokenStatus>(t.status());
  o.reach = t.reach();
  o.stops = t.stops();
  return o;
}

idl::HandshakeToken toIdl(const HandshakeToken& t) {
  idl::HandshakeToken o;
  o.agent(t.agent);
  o.corridor(t.corridor);
  o.version(t.version);
  o.seq(t.seq);
  o.status(static_cast<std::uint8_t>(t.status));
  o.direction(static_cast<std::uint8_t>(t.direction));
  o.date(t.date);
  o.acks().reserve(t.acks.size());
  for (const HandshakeAck& a : t.acks) {
    idl::HandshakeAck ack;
    ack.agent(a.agent);
    ack.seq(a.seq);
    o.acks().push_back(ack);
  }
  o.reach(t.reach);
  o.stops(t.stops);
  o.parked(t.parked);
  return o;
}

std::optional<HandshakeToken> fromIdl(const idl::HandshakeToken& t) {
  if (t.status() > static_cast<std::uint8_t>(HandshakeStatus::kDone) || t.direction() > 1)
    return std::nullopt;
  HandshakeToken o;
  o.agent = t.agent();
  o.corridor = t.corridor();
  o.version = t.version();
  o.seq = t.seq();
  o.status = static_cast<HandshakeStatus>(t.status());
  o.direction = static_cast<std::int8_t>(t.direction());
  o.date = t.date();
  o.acks.reserve(t.acks().size());
  for (const idl::HandshakeAck& a : t.acks()) o.acks.push_back(HandshakeAck{a.agent(), a.seq()});
  o.reach = t.reach();
  o.stops = t.stops();
  o.parked = t.parked();
  return o;
}

idl::GroupKey toIdl(const FallbackGroupKey& k) {
  idl::GroupKey o;
  o.initiator(k.initiator);
  o.request_step(k.requestStep);
  return o;
}

FallbackGroupKey fromIdl(const idl::GroupKey& k) {
  return {k.initiator(), k.request_step()};
}

void addToBundle(const FallbackOutbox& outbox, idl::StateBundle& bundle) {
  for (const FallbackRequest& r : outbox.requests) {
    idl::FallbackRequest o;
    o.sender(r.sender);
    o.group(toIdl(r.group));
    o.hop(static_cast<std::uint8_t>(r.hop));
    bundle.requests().push_back(o);
  }
  for (const FallbackJoin& j : outbox.joins) {
    idl::FallbackJoin o;
    o.sender(j.sender);
    o.group(toIdl(j.group));
    o.recipients(j.recipients);
    o.position_x(j.position.x());
    o.position_y(j.position.y());
    o.goal_x(j.goal.x());
    o.goal_y(j.goal.y());
    for (const Vec2& w : j.route) {
      o.route().push_back(w.x());
      o.route().push_back(w.y());
    }
    for (const SeenAgent& a : j.seen) {
      idl::SeenAgent seen;
      seen.id(a.id);
      seen.cell(a.cell);
      o.seen().push_back(seen);
    }
    bundle.joins().push_back(std::move(o));
  }
  for (const FallbackPlan& p : outbox.plans) {
    idl::FallbackPlan o;
    o.sender(p.sender);
    o.group(toIdl(p.group));
    o.recipients(p.recipients);
    o.solved(p.solved);
    o.deadline(p.deadline);
    for (const MemberPath& m : p.paths) {
      idl::MemberPath path;
      path.agent(m.agent);
      path.cells(m.cells);
      o.paths().push_back(std::move(path));
    }
    bundle.plans().push_back(std::move(o));
  }
  for (const FallbackProgress& p : outbox.progress) {
    idl::FallbackProgress o;
    o.sender(p.sender);
    o.group(toIdl(p.group));
    o.recipients(p.recipients);
    o.reached(p.reached);
    bundle.progress().push_back(std::move(o));
  }
}

FallbackOutbox fallbackOf(const idl::StateBundle& bundle) {
  FallbackOutbox out;
  for (const idl::FallbackRequest& r : bundle.requests())
    out.requests.push_back({r.sender(), fromIdl(r.group()), static_cast<std::int8_t>(r.hop())});
  for (const idl::FallbackJoin& j : bundle.joins()) {
    FallbackJoin o;
    o.sender = j.sender();
    o.group = fromIdl(j.group());
    o.recipients = j.recipients();
    o.position = Vec2(j.position_x(), j.position_y());
    o.goal = Vec2(j.goal_x(), j.goal_y());
    for (std::size_t k = 0; k + 1 < j.route().size(); k += 2)
      o.route.emplace_back(j.route()[k], j.route()[k + 1]);
    for (const idl::SeenAgent& a : j.seen()) o.seen.push_back({a.id(), a.cell()});
    out.joins.push_back(std::move(o));
  }
  for (const idl::FallbackPlan& p : bundle.plans()) {
    FallbackPlan o;
    o.sender = p.sender();
    o.group = fromIdl(p.group());
    o.recipients = p.recipients();
    o.solved = p.solved();
    o.deadline = p.deadline();
    for (const idl::MemberPath& m : p.paths()) o.paths.push_back({m.agent(), m.cells()});
    out.plans.push_back(std::move(o));
  }
  for (const idl::FallbackProgress& p : bundle.progress())
    out.progress.push_back({p.sender(), fromIdl(p.group()), p.recipients(), p.reached()});
  return out;
}

namespace {

std::vector<std::uint32_t> nonzeroBins(const DurationHistogram& h) {
  std::vector<std::uint32_t> out;
  const auto& bins = h.bins();
  for (std::size_t i = 0; i < bins.size(); ++i) {
    if (bins[i] == 0) continue;
    out.push_back(static_cast<std::uint32_t>(i));
    out.push_back(bins[i]);
  }
  return out;
}

void addBins(const std::vector<std::uint32_t>& pairs, DurationHistogram& h) {
  std::vector<std::uint32_t> counts(DurationHistogram::kBins, 0);
  for (std::size_t i = 0; i + 1 < pairs.size(); i += 2)
    counts[std::min<std::size_t>(pairs[i], counts.size() - 1)] += pairs[i + 1];
  h.addCounts(counts.data(), counts.size());
}

}  // namespace

void addLoopStats(const LoopStats& stats, idl::StateBundle& bundle) {
  bundle.loop_stats(true);
  bundle.loop_cycles(stats.cycles);
  bundle.loop_misses(stats.deadlineMisses);
  bundle.loop_skipped(stats.skipped);
  bundle.start_lag_bins(nonzeroBins(stats.startLag));
  bundle.state_age_bins(nonzeroBins(stats.stateAge));
}

std::optional<LoopStats> loopStatsOf(const idl::StateBundle& bundle) {
  if (!bundle.loop_stats()) return std::nullopt;
  LoopStats s;
  s.cycles = std::max<std::int64_t>(bundle.loop_cycles(), 0);
  s.deadlineMisses = std::max<std::int64_t>(bundle.loop_misses(), 0);
  s.skipped = std::max<std::int64_t>(bundle.loop_skipped(), 0);
  addBins(bundle.start_lag_bins(), s.startLag);
  addBins(bundle.state_age_bins(), s.stateAge);
  return s;
}

}  // namespace corca::dds
