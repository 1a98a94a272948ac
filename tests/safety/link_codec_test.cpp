// The datagram codec: layout round trip, length checks, and authentication of every bit.
#include <gtest/gtest.h>

#include "tests/safety/link_rig.hpp"

namespace fsae::safety::test {
namespace {

Datagram sample() {
  Datagram d;
  d.type = MessageType::status;
  d.flags = flags::go | flags::reset;
  d.car_id = 0xA1B2C3D4;
  d.session_id = 0x0102030405060708ULL;
  d.sequence = 0x1112131415161718ULL;
  d.send_time_ns = -5;
  d.peer_session = 0x2122232425262728ULL;
  d.echo_sequence = 0x3132333435363738ULL;
  d.echo_send_time_ns = 0x4142434445464748LL;
  d.status =
      StatusBody{1, 2, 3, 1, 0x51525354, 999, 0x61626364, 0x7172737475767778ULL, true, false, true};
  return d;
}

TEST(SafetyCodec, RoundTripKeepsEveryField) {
  ASSERT_TRUE(crypto_init());
  const LinkKey key = test_key();
  Bytes b{};
  const Datagram d = sample();
  encode(d, key, b);
  EXPECT_EQ(b[0], 'F');
  EXPECT_EQ(b[1], 'S');
  EXPECT_EQ(b[2], 'H');
  EXPECT_EQ(b[3], 'B');
  EXPECT_EQ(b[4], kWireVersion);
  EXPECT_EQ(b[8], 0xD4);  // little-endian car id
  Datagram out;
  ASSERT_EQ(decode(b, key, out), DecodeResult::ok);
  EXPECT_EQ(out.type, d.type);
  EXPECT_EQ(out.flags, d.flags);
  EXPECT_EQ(out.car_id, d.car_id);
  EXPECT_EQ(out.session_id, d.session_id);
  EXPECT_EQ(out.sequence, d.sequence);
  EXPECT_EQ(out.send_time_ns, d.send_time_ns);
  EXPECT_EQ(out.peer_session, d.peer_session);
  EXPECT_EQ(out.echo_sequence, d.echo_sequence);
  EXPECT_EQ(out.echo_send_time_ns, d.echo_send_time_ns);
  EXPECT_EQ(out.status.state, 1);
  EXPECT_EQ(out.status.trip_reason, 2);
  EXPECT_EQ(out.status.arm_step, 3);
  EXPECT_EQ(out.status.mode, 1);
  EXPECT_EQ(out.status.causes, 0x51525354U);
  EXPECT_EQ(out.status.link_quality_permille, 999);
  EXPECT_EQ(out.status.control_emergency_code, 0x61626364U);
  EXPECT_EQ(out.status.dropped, 0x7172737475767778ULL);
  EXPECT_EQ(b[74], 0b101);  // read-back: wired, no power, brake applied
  EXPECT_TRUE(out.status.readback_wired);
  EXPECT_FALSE(out.status.drive_power_sense);
  EXPECT_TRUE(out.status.brake_sense);
  Datagram power = d;
  power.status.drive_power_sense = true;
  power.status.brake_sense = false;
  encode(power, key, b);
  EXPECT_EQ(b[74], 0b011);
  ASSERT_EQ(decode(b, key, out), DecodeResult::ok);
  EXPECT_TRUE(out.status.drive_power_sense);
  EXPECT_FALSE(out.status.brake_sense);
}

// Byte 74 carries the three read-back bits on their own: wired 1, drive power 2, brake 4. Every
// combination, so no bit leaks into another (the mutation check found a false readback_wired
// never encoded, and drive power and brake never sensed without it).
TEST(SafetyCodec, EveryCombinationOfTheReadbackBitsRoundTripsAlone) {
  ASSERT_TRUE(crypto_init());
  const LinkKey key = test_key();
  for (unsigned bits = 0; bits < 8; ++bits) {
    Datagram d = sample();
    d.status.readback_wired = (bits & 1U) != 0;
    d.status.drive_power_sense = (bits & 2U) != 0;
    d.status.brake_sense = (bits & 4U) != 0;
    Bytes b{};
    encode(d, key, b);
    EXPECT_EQ(b[74], bits);
    Datagram out;
    ASSERT_EQ(decode(b, key, out), DecodeResult::ok);
    EXPECT_EQ(out.status.readback_wired, d.status.readback_wired) << "bits " << bits;
    EXPECT_EQ(out.status.drive_power_sense, d.status.drive_power_sense) << "bits " << bits;
    EXPECT_EQ(out.status.brake_sense, d.status.brake_sense) << "bits " << bits;
  }
}

TEST(SafetyCodec, EncodeWritesEveryByteWhateverTheBufferHeld) {
  const LinkKey key = test_key();
  Bytes dirty;
  dirty.fill(0xFF);
  encode(sample(), key, dirty);
  Bytes clean{};
  encode(sample(), key, clean);
  EXPECT_EQ(dirty, clean);
  Datagram out;
  EXPECT_EQ(decode(dirty, key, out), DecodeResult::ok);
}

TEST(SafetyCodec, LengthIsCheckedFirst) {
  const LinkKey key = test_key();
  Bytes b{};
  encode(sample(), key, b);
  std::vector<std::uint8_t> longer(b.begin(), b.end());
  longer.push_back(0);
  Datagram out;
  out.car_id = 99;
  EXPECT_EQ(decode(std::span(b.data(), kDatagramBytes - 1), key, out), DecodeResult::truncated);
  EXPECT_EQ(decode(std::span(b.data(), 0), key, out), DecodeResult::truncated);
  EXPECT_EQ(decode(longer, key, out), DecodeResult::oversized);
  EXPECT_EQ(out.car_id, 99U);  // untouched on failure
}

TEST(SafetyCodec, EveryFlippedBitFailsTheMac) {
  const LinkKey key = test_key();
  Bytes b{};
  encode(sample(), key, b);
  for (std::size_t bit = 0; bit < kDatagramBytes * 8; ++bit) {
    Bytes c = b;
    c[bit / 8] = static_cast<std::uint8_t>(c[bit / 8] ^ (1U << (bit % 8)));
    Datagram out;
    ASSERT_EQ(decode(c, key, out), DecodeResult::bad_mac) << "bit " << bit;
  }
}

TEST(SafetyCodec, AnotherKeyFailsTheMac) {
  Bytes b{};
  encode(sample(), test_key(1), b);
  Datagram out;
  EXPECT_EQ(decode(b, test_key(2), out), DecodeResult::bad_mac);
}

TEST(SafetyCodec, AuthenticButMalformedIsRefused) {
  const LinkKey key = test_key();
  struct Edit {
    std::size_t offset;
    std::uint8_t value;
  };
  // {4, 1}: a version-1 peer (byte 74 was reserved then); {74, 8}: an unknown read-back bit.
  const Edit edits[] = {{0, 'X'},  {4, 1},  {4, 0},  {5, 0},  {5, 4}, {6, 0x10},
                        {7, 0x80}, {12, 1}, {15, 1}, {74, 8}, {75, 1}};
  for (const Edit& e : edits) {
    Bytes b{};
    encode(sample(), key, b);
    b[e.offset] = e.value;
    reseal(b, key);
    Datagram out;
    EXPECT_EQ(decode(b, key, out), DecodeResult::malformed) << "offset " << e.offset;
  }
  for (std::uint8_t type = 1; type <= 3; ++type) {
    Bytes b{};
    encode(sample(), key, b);
    b[5] = type;
    b[6] = static_cast<std::uint8_t>(flags::all);
    reseal(b, key);
    Datagram out;
    EXPECT_EQ(decode(b, key, out), DecodeResult::ok) << int(type);
    EXPECT_EQ(static_cast<int>(out.type), type);
  }
}

TEST(SafetyCodec, BytesEightyOnAreTheBaseRoundTripInAHeartbeatAndDroppedInAStatus) {
  const LinkKey key = test_key();
  Datagram hb = sample();
  hb.type = MessageType::heartbeat;
  hb.base_rtt_ns = 12'345'678;
  Bytes b{};
  encode(hb, key, b);
  Datagram out;
  ASSERT_EQ(decode(b, key, out), DecodeResult::ok);
  EXPECT_EQ(out.base_rtt_ns, 12'345'678);
  EXPECT_EQ(out.status.dropped, 0U) << "a heartbeat has no dropped count";
  hb.type = MessageType::stop;
  encode(hb, key, b);
  ASSERT_EQ(decode(b, key, out), DecodeResult::ok);
  EXPECT_EQ(out.base_rtt_ns, 12'345'678);
  encode(sample(), key, b);
  ASSERT_EQ(decode(b, key, out), DecodeResult::ok);
  EXPECT_EQ(out.base_rtt_ns, 0) << "a status has no base round trip";
  EXPECT_EQ(out.status.dropped, 0x7172737475767778ULL);
  // An authentic heartbeat with a negative round trip is a base-station bug: refused.
  hb.type = MessageType::heartbeat;
  hb.base_rtt_ns = -1;
  encode(hb, key, b);
  EXPECT_EQ(decode(b, key, out), DecodeResult::malformed);
  hb.base_rtt_ns = 0;  // not measured yet
  encode(hb, key, b);
  ASSERT_EQ(decode(b, key, out), DecodeResult::ok);
  EXPECT_EQ(out.base_rtt_ns, 0);
}

TEST(SafetyCodec, ResultNames) {
  EXPECT_STREQ(to_string(DecodeResult::ok), "ok");
  EXPECT_STREQ(to_string(DecodeResult::truncated), "truncated");
  EXPECT_STREQ(to_string(DecodeResult::oversized), "oversized");
  EXPECT_STREQ(to_string(DecodeResult::bad_mac), "bad_mac");
  EXPECT_STREQ(to_string(DecodeResult::malformed), "malformed");
  EXPECT_STREQ(to_string(static_cast<DecodeResult>(9)), "unknown");
  const char* names[] = {"heartbeat", "stop",      "truncated", "oversized",
                         "bad_mac",   "malformed", "wrong_car", "wrong_type",
                         "replay",    "reorder",   "stale",     "unsynced"};
  for (int i = 0; i < kRxResultCount; ++i) {
    EXPECT_STREQ(to_string(static_cast<RxResult>(i)), names[i]);
  }
  EXPECT_STREQ(to_string(static_cast<RxResult>(kRxResultCount)), "unknown");
}

}  // namespace
}  // namespace fsae::safety::test
