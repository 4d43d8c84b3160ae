// The corridor handshake's token over DDS (idl HandshakeToken, dds/convert.h): the core's token
// goes through the generated type and Fast CDR and comes back equal, acknowledgements, layer
// fields and an incarnation in the high bits of version and seq included; a status outside the
// protocol's is dropped.
#include <fastrtps/rtps/common/SerializedPayload.h>
#include <gtest/gtest.h>

#include "dds/convert.h"
#include "idl/corca_messagesPubSubTypes.h"

namespace {

using eprosima::fastrtps::rtps::SerializedPayload_t;

corca::idl::HandshakeToken throughCdr(const corca::idl::HandshakeToken& in) {
  corca::idl::HandshakeTokenPubSubType type;
  SerializedPayload_t payload(
      type.getSerializedSizeProvider(const_cast<corca::idl::HandshakeToken*>(&in))());
  EXPECT_TRUE(type.serialize(const_cast<corca::idl::HandshakeToken*>(&in), &payload));
  corca::idl::HandshakeToken out;
  EXPECT_TRUE(type.deserialize(&payload, &out));
  EXPECT_TRUE(type.m_isGetKeyDefined);
  return out;
}

TEST(HandshakeIdl, TheCoreTokenRoundTripsEqual) {
  corca::HandshakeToken t;
  t.agent = 17;
  t.corridor = 865;
  t.version = (std::uint64_t{3} << 32) + 41;  // incarnation 3
  t.seq = (std::int64_t{3} << 32) + 2;
  t.status = corca::HandshakeStatus::kGranted;
  t.direction = 1;
  t.date = -1;
  t.acks = {{2, 5}, {40, (std::int64_t{1} << 32) + 1}};
  t.reach = 4;
  t.stops = true;
  t.parked = false;
  const auto back = corca::dds::fromIdl(throughCdr(corca::dds::toIdl(t)));
  ASSERT_TRUE(back);
  EXPECT_EQ(*back, t);
}

TEST(HandshakeIdl, AStatusOutsideTheProtocolIsDropped) {
  corca::idl::HandshakeToken raw = corca::dds::toIdl(corca::HandshakeToken{});
  raw.status(9);
  EXPECT_FALSE(corca::dds::fromIdl(raw));
  raw.status(0);
  raw.direction(2);
  EXPECT_FALSE(corca::dds::fromIdl(raw));
}

}  // namespace
