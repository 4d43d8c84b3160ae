// The fault transport's look at a datagram (dds/rtps_peek.h): RTPS or not, the sender's GUID
// prefix, and user traffic (faulted) against discovery and liveliness (never faulted).
#include "dds/rtps_peek.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

namespace corca::dds {
namespace {

using Bytes = std::vector<std::uint8_t>;

Bytes header() {
  Bytes b = {'R', 'T', 'P', 'S', 2, 3, 1, 15};
  for (std::uint8_t i = 1; i <= 12; ++i) b.push_back(i);
  return b;
}

// A submessage: id, flags (little-endian), its body.
void add(Bytes& m, std::uint8_t id, const Bytes& body, bool little = true) {
  m.push_back(id);
  m.push_back(little ? 0x01 : 0x00);
  const auto n = static_cast<std::uint16_t>(body.size());
  if (little) {
    m.push_back(static_cast<std::uint8_t>(n & 0xff));
    m.push_back(static_cast<std::uint8_t>(n >> 8));
  } else {
    m.push_back(static_cast<std::uint8_t>(n >> 8));
    m.push_back(static_cast<std::uint8_t>(n & 0xff));
  }
  m.insert(m.end(), body.begin(), body.end());
}

// DATA: extraFlags, octetsToInlineQos, readerId, writerId (kind last), sequence number.
Bytes data(std::uint8_t writerKind) {
  return {0, 0, 16, 0, 0, 0, 0, 0, 0, 0, 1, writerKind, 0, 0, 0, 0, 1, 0, 0, 0};
}
// HEARTBEAT and ACKNACK: readerId, writerId, then counts.
Bytes endpoints(std::uint8_t writerKind) {
  return {0, 0, 1, 0x07, 0, 0, 1, writerKind, 0, 0, 0, 0};
}
const Bytes kInfoTs = {1, 2, 3, 4, 5, 6, 7, 8};

TEST(RtpsPeek, ReadsTheSendersPrefix) {
  Bytes m = header();
  add(m, 0x15, data(0x02));
  const RtpsPeek p = peekRtps(m.data(), m.size());
  EXPECT_TRUE(p.rtps);
  for (std::uint8_t i = 0; i < 12; ++i) EXPECT_EQ(p.sender[i], i + 1);
  EXPECT_TRUE(p.user);
}

TEST(RtpsPeek, UserDataHeartbeatsAndAcknacksAreUserTraffic) {
  for (std::uint8_t id : {0x06, 0x07, 0x08}) {
    Bytes m = header();
    add(m, 0x09, kInfoTs);
    add(m, id, endpoints(0x03), id != 0x07);  // either byte order
    EXPECT_TRUE(peekRtps(m.data(), m.size()).user) << int(id);
  }
  Bytes m = header();
  add(m, 0x0e, Bytes(12, 9));  // INFO_DST
  add(m, 0x16, data(0x02));    // DATA_FRAG
  EXPECT_TRUE(peekRtps(m.data(), m.size()).user);
}

TEST(RtpsPeek, DiscoveryAndLivelinessAreNot) {
  for (std::uint8_t kind : {0xc2, 0xc3, 0xc7}) {  // SPDP/SEDP/WLP writers, builtin readers
    Bytes m = header();
    add(m, 0x15, data(kind));
    EXPECT_FALSE(peekRtps(m.data(), m.size()).user) << int(kind);
  }
  // One builtin submessage among user ones: the datagram is left whole.
  Bytes m = header();
  add(m, 0x15, data(0x02));
  add(m, 0x07, endpoints(0xc2));
  EXPECT_FALSE(peekRtps(m.data(), m.size()).user);
}

TEST(RtpsPeek, NothingThatNamesAWriterIsNotUserTraffic) {
  Bytes m = header();
  add(m, 0x09, kInfoTs);
  EXPECT_TRUE(peekRtps(m.data(), m.size()).rtps);
  EXPECT_FALSE(peekRtps(m.data(), m.size()).user);
  const Bytes h = header();
  EXPECT_FALSE(peekRtps(h.data(), h.size()).user);
}

TEST(RtpsPeek, ALastSubmessageOfLengthZeroRunsToTheEnd) {
  Bytes m = header();
  add(m, 0x09, kInfoTs);
  const Bytes body = data(0x02);
  m.insert(m.end(), {0x15, 0x01, 0, 0});
  m.insert(m.end(), body.begin(), body.end());
  EXPECT_TRUE(peekRtps(m.data(), m.size()).user);
}

TEST(RtpsPeek, WhatIsNotRtpsOrIsTruncatedIsLeftAlone) {
  Bytes m = header();
  m[0] = 'X';
  add(m, 0x15, data(0x02));
  EXPECT_FALSE(peekRtps(m.data(), m.size()).rtps);
  EXPECT_FALSE(peekRtps(m.data(), 10).rtps);
  Bytes cut = header();
  add(cut, 0x15, data(0x02));
  cut.resize(cut.size() - 12);  // the length promises more than there is
  const RtpsPeek p = peekRtps(cut.data(), cut.size());
  EXPECT_TRUE(p.rtps);
  EXPECT_FALSE(p.user);
}

}  // namespace
}  // namespace corca::dds
