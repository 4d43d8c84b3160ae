#include "dds/convert.h"

namespace corca::dds {

idl::AgentState toIdl(const AgentState& s) {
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
  return o;
}

CorridorToken fromIdl(const idl::CorridorToken& t) {
  CorridorToken o;
  o.agent = t.agent();
  o.corridor = t.corridor();
  o.direction = static_cast<std::int8_t>(t.direction());
  o.claimStep = t.claim_step();
  o.status = static_cast<TokenStatus>(t.status());
  return o;
}

}  // namespace corca::dds
