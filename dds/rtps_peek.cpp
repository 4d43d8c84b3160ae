#include "dds/rtps_peek.h"

#include <algorithm>
#include <optional>

namespace corca::dds {
namespace {

constexpr std::size_t kHeaderSize = 20;
constexpr std::size_t kSubmessageHeaderSize = 4;

// Submessages whose body names a writer, and where its entity id lies in the body.
std::optional<std::size_t> writerIdOffset(std::uint8_t id) {
  switch (id) {
    case 0x06:  // ACKNACK: readerId, writerId (the remote writer)
    case 0x07:  // HEARTBEAT
    case 0x08:  // GAP
    case 0x12:  // NACK_FRAG
    case 0x13:  // HEARTBEAT_FRAG
      return 4;
    case 0x15:  // DATA: extraFlags, octetsToInlineQos, readerId, writerId
    case 0x16:  // DATA_FRAG
      return 8;
    default:
      return std::nullopt;
  }
}

// Builtin entities (discovery, liveliness) have both high bits of their kind set (9.3.1.2).
bool builtin(std::uint8_t kind) {
  return (kind & 0xC0) == 0xC0;
}

}  // namespace

RtpsPeek peekRtps(const std::uint8_t* data, std::size_t size) {
  RtpsPeek peek;
  if (size < kHeaderSize || data[0] != 'R' || data[1] != 'T' || data[2] != 'P' || data[3] != 'S')
    return peek;
  peek.rtps = true;
  std::copy(data + 8, data + 20, peek.sender.begin());
  bool anyUser = false;
  std::size_t at = kHeaderSize;
  while (at + kSubmessageHeaderSize <= size) {
    const std::uint8_t id = data[at];
    const bool little = (data[at + 1] & 0x01) != 0;
    const std::size_t length =
        little ? data[at + 2] | (data[at + 3] << 8) : (data[at + 2] << 8) | data[at + 3];
    const std::size_t body = at + kSubmessageHeaderSize;
    // Length 0 on anything but PAD and INFO_TS: the submessage runs to the end of the message.
    const std::size_t end = length == 0 && id != 0x01 && id != 0x09 ? size : body + length;
    if (end > size) return peek;  // truncated: not ours to judge, let Fast DDS refuse it
    if (const auto offset = writerIdOffset(id)) {
      if (body + *offset + 4 > end) return peek;
      if (builtin(data[body + *offset + 3])) return peek;
      anyUser = true;
    }
    at = end;
  }
  peek.user = anyUser;
  return peek;
}

}  // namespace corca::dds
