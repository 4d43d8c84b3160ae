// What the fault transport (dds/fault_transport.h) needs to know of a datagram before Fast DDS
// reads it: whether it is RTPS, who sent it (the GUID prefix in its header), and whether it is
// user traffic (every submessage that names an endpoint names a user one) or builtin traffic
// (participant and endpoint discovery, liveliness: entity kinds with both high bits set), which
// stays unfaulted. The RTPS 2.x wire format (OMG DDSI-RTPS 2.5, sections 8.3.3 and 9.4): a
// 20-byte header ("RTPS", version, vendor, prefix), then submessages of a 4-byte header (id,
// flags, little- or big-endian length) and a body. No Fast DDS: bytes in, facts out.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace corca::dds {

struct RtpsPeek {
  bool rtps = false;  // starts with a valid RTPS header
  std::array<std::uint8_t, 12> sender{};
  // Every submessage that names a writer names a user one, and at least one does.
  bool user = false;
};

RtpsPeek peekRtps(const std::uint8_t* data, std::size_t size);

}  // namespace corca::dds
