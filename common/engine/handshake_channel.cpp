#include "common/engine/handshake_channel.h"

#include <algorithm>

namespace corca {

void HandshakeChannel::advance() {
  delivered_.swap(outbox_);
  outbox_.clear();
  std::sort(delivered_.begin(), delivered_.end(),
            [](const HandshakeToken& a, const HandshakeToken& b) {
              return a.corridor != b.corridor ? a.corridor < b.corridor : a.agent < b.agent;
            });
}

void HandshakeChannel::deliver(std::int32_t self, std::span<const std::int32_t> corridors,
                               std::vector<const HandshakeToken*>& out) const {
  out.clear();
  auto from = delivered_.begin();
  for (const std::int32_t c : corridors) {
    from = std::lower_bound(from, delivered_.end(), c,
                            [](const HandshakeToken& t, std::int32_t x) { return t.corridor < x; });
    for (auto it = from; it != delivered_.end() && it->corridor == c; ++it)
      if (it->agent != self) out.push_back(&*it);
  }
}

}  // namespace corca
