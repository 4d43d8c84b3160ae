// Peers for the membership tests: opaque ids told apart by their first byte.
#pragma once

#include <cstdint>

#include "common/membership/peer.h"

namespace corca::membership::test {

inline PeerId peer(std::uint8_t n) {
  PeerId p{};
  p[0] = n;
  return p;
}

}  // namespace corca::membership::test
