// The values the run protocol (common/membership) is fed with: who sent something, and when.
// A peer is opaque here: the DDS adapter maps a participant's 12-byte GUID prefix to it, a test
// writes one by hand. Time is a plain number in whatever unit the process chose (seconds of a
// wall clock, or steps of a step counter); the protocol only compares and subtracts it.
#pragma once

#include <array>
#include <cstdint>

namespace corca::membership {

using PeerId = std::array<std::uint8_t, 12>;
using Time = double;

}  // namespace corca::membership
