#include "common/protocol/agent_handshakes.h"

#include <algorithm>

namespace corca {

AgentHandshakes::AgentHandshakes(std::int32_t self,
                                 const std::vector<std::array<std::vector<int>, 2>>& groups) {
  for (std::size_t c = 0; c < groups.size(); ++c) {
    std::vector<std::int32_t> group(groups[c][0].begin(), groups[c][0].end());
    group.insert(group.end(), groups[c][1].begin(), groups[c][1].end());
    if (std::find(group.begin(), group.end(), self) == group.end()) continue;
    corridors_.push_back(static_cast<std::int32_t>(c));
    handshakes_.emplace_back(self, static_cast<std::int32_t>(c), std::move(group));
  }
}

CorridorHandshake* AgentHandshakes::of(std::int32_t corridor) {
  const auto it = std::lower_bound(corridors_.begin(), corridors_.end(), corridor);
  if (it == corridors_.end() || *it != corridor) return nullptr;
  return &handshakes_[static_cast<std::size_t>(it - corridors_.begin())];
}

const CorridorHandshake* AgentHandshakes::of(std::int32_t corridor) const {
  return const_cast<AgentHandshakes*>(this)->of(corridor);
}

void AgentHandshakes::receive(const HandshakeToken& token) {
  if (CorridorHandshake* h = of(token.corridor)) h->receive(token);
}

void AgentHandshakes::memberLost(std::int32_t agent) {
  for (CorridorHandshake& h : handshakes_) h.memberLost(agent);
}

std::vector<HandshakeToken> AgentHandshakes::publish() {
  std::vector<HandshakeToken> tokens;
  tokens.reserve(handshakes_.size());
  for (CorridorHandshake& h : handshakes_) tokens.push_back(h.publish());
  return tokens;
}

}  // namespace corca
