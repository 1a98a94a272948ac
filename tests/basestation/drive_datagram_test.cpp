// The drive datagram (basestation/drive_datagram.hpp): a round trip, then every refusal by its
// name: truncated, oversized, bad MAC (wrong key, a flipped bit), malformed, out-of-range
// values (NaN, steering 1.5), replayed or reordered sequences, another session while one
// drives, a replaced session's replay; and the dead-man rule of what is forwarded.
#include "basestation/drive_datagram.hpp"

#include <gtest/gtest.h>
#include <sodium.h>

#include <cmath>
#include <limits>
#include <vector>

namespace fsae::basestation {
namespace {

constexpr std::int64_t kSwitchNs = 1'000'000'000;

// Each test runs as its own process (gtest_discover_tests): each initialises libsodium.
safety::LinkKey key(std::uint8_t fill) {
  EXPECT_GE(sodium_init(), 0);
  safety::LinkKey k;
  k.bytes.fill(fill);
  return k;
}

DriveDatagram sample() {
  DriveDatagram d;
  d.session_id = 0x1122334455667788ULL;
  d.sequence = 42;
  d.send_time_ns = 123'456'789;
  d.steering = -0.25F;
  d.throttle = 0.5F;
  d.brake = 0.125F;
  d.deadman_held = true;
  return d;
}

DriveBytes encoded(const DriveDatagram& d, const safety::LinkKey& k) {
  DriveBytes b{};
  encode_drive(d, k, b);
  return b;
}

// Re-signs after editing the body, so only the edited field is wrong.
void resign(DriveBytes& b, const safety::LinkKey& k) {
  crypto_auth(b.data() + kDriveBodyBytes, b.data(), kDriveBodyBytes, k.bytes.data());
}

TEST(DriveDatagram, ARoundTripKeepsEveryField) {
  DriveDatagram out;
  ASSERT_EQ(decode_drive(encoded(sample(), key(1)), key(1), out), DriveResult::fresh);
  const DriveDatagram in = sample();
  EXPECT_EQ(out.session_id, in.session_id);
  EXPECT_EQ(out.sequence, in.sequence);
  EXPECT_EQ(out.send_time_ns, in.send_time_ns);
  EXPECT_EQ(out.steering, in.steering);
  EXPECT_EQ(out.throttle, in.throttle);
  EXPECT_EQ(out.brake, in.brake);
  EXPECT_TRUE(out.deadman_held);
  EXPECT_EQ(kDriveDatagramBytes, 80U);
  // The magic is the wire's first bytes: "FSJD".
  const DriveBytes b = encoded(sample(), key(1));
  EXPECT_EQ(std::string(b.begin(), b.begin() + 4), "FSJD");
}

TEST(DriveDatagram, WrongLengthsAreRefusedByTheirLengthAlone) {
  const DriveBytes b = encoded(sample(), key(1));
  DriveDatagram out;
  out.sequence = 7;
  EXPECT_EQ(decode_drive(std::span(b.data(), 0), key(1), out), DriveResult::truncated);
  EXPECT_EQ(decode_drive(std::span(b.data(), b.size() - 1), key(1), out), DriveResult::truncated);
  std::vector<std::uint8_t> longer(b.begin(), b.end());
  longer.push_back(0);
  EXPECT_EQ(decode_drive(longer, key(1), out), DriveResult::oversized);
  EXPECT_EQ(out.sequence, 7U) << "out is untouched on a refusal";
}

TEST(DriveDatagram, AnotherKeyOrAFlippedBitIsABadMac) {
  DriveDatagram out;
  EXPECT_EQ(decode_drive(encoded(sample(), key(2)), key(1), out), DriveResult::bad_mac);
  for (const std::size_t at : {std::size_t{0}, std::size_t{33}, kDriveBodyBytes + 3}) {
    DriveBytes b = encoded(sample(), key(1));
    b[at] ^= 0x01;
    EXPECT_EQ(decode_drive(b, key(1), out), DriveResult::bad_mac) << "byte " << at;
  }
}

TEST(DriveDatagram, AuthenticButMalformedIsRefused) {
  DriveDatagram out;
  // magic, version, unknown flag bit, reserved bytes 6 and 44.
  for (const auto& [at, value] : {std::pair{0, 0x00}, std::pair{4, 2}, std::pair{5, 0x02},
                                  std::pair{6, 1}, std::pair{44, 1}}) {
    DriveBytes b = encoded(sample(), key(1));
    b[static_cast<std::size_t>(at)] = static_cast<std::uint8_t>(value);
    resign(b, key(1));
    EXPECT_EQ(decode_drive(b, key(1), out), DriveResult::malformed) << "byte " << at;
  }
  DriveDatagram zero = sample();
  zero.session_id = 0;
  EXPECT_EQ(decode_drive(encoded(zero, key(1)), key(1), out), DriveResult::malformed);
}

TEST(DriveDatagram, ValuesOutsideTheirRangesOrNaNAreRefused) {
  DriveDatagram out;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  struct Case {
    float steering, throttle, brake;
    bool ok;
  };
  // Each range's ends are accepted, just beyond them refused.
  for (const Case c :
       {Case{1.0F, 0, 0, true}, Case{-1.0F, 1.0F, 1.0F, true}, Case{1.5F, 0, 0, false},
        Case{std::nextafter(1.0F, 2.0F), 0, 0, false},
        Case{std::nextafter(-1.0F, -2.0F), 0, 0, false}, Case{nan, 0, 0, false},
        Case{0, -0.001F, 0, false}, Case{0, 1.001F, 0, false}, Case{0, nan, 0, false},
        Case{0, 0, inf, false}, Case{0, 0, -0.5F, false}, Case{0, 0, nan, false}}) {
    DriveDatagram d = sample();
    d.steering = c.steering;
    d.throttle = c.throttle;
    d.brake = c.brake;
    EXPECT_EQ(decode_drive(encoded(d, key(1)), key(1), out),
              c.ok ? DriveResult::fresh : DriveResult::out_of_range)
        << c.steering << " " << c.throttle << " " << c.brake;
  }
}

TEST(DriveReceiver, OldSequencesAreRefusedAndEveryRefusalIsCountedByName) {
  DriveReceiver rx(key(1), kSwitchNs);
  DriveSender tx(key(1), 99);
  DriveBytes first{}, second{};
  tx.make(10, 0.1F, 0.2F, 0.0F, true, first);
  tx.make(20, 0.1F, 0.3F, 0.0F, true, second);
  DriveDatagram out;
  EXPECT_EQ(rx.accept(first, 1'000, out), DriveResult::fresh);
  EXPECT_EQ(out.sequence, 1U);
  EXPECT_EQ(rx.accept(second, 2'000, out), DriveResult::fresh);
  EXPECT_EQ(rx.accept(second, 3'000, out), DriveResult::old_sequence) << "replayed";
  EXPECT_EQ(rx.accept(first, 4'000, out), DriveResult::old_sequence) << "reordered";
  EXPECT_EQ(rx.accept(std::span(first.data(), 5), 5'000, out), DriveResult::truncated);
  EXPECT_EQ(rx.accept(encoded(sample(), key(3)), 6'000, out), DriveResult::bad_mac);
  EXPECT_EQ(rx.count(DriveResult::fresh), 2U);
  EXPECT_EQ(rx.count(DriveResult::old_sequence), 2U);
  EXPECT_EQ(rx.count(DriveResult::truncated), 1U);
  EXPECT_EQ(rx.count(DriveResult::bad_mac), 1U);
  EXPECT_EQ(rx.last_fresh_ns(), 2'000) << "only fresh datagrams refresh it";
  EXPECT_STREQ(to_string(DriveResult::wrong_session), "wrong_session");
  EXPECT_STREQ(to_string(DriveResult::retired_session), "retired_session");
}

TEST(DriveReceiver, AnotherSessionIsRefusedWhileOneDrivesAndAdoptedAfterItsSilence) {
  DriveReceiver rx(key(1), kSwitchNs);
  DriveSender a(key(1), 1), b(key(1), 2), c(key(1), 3);
  DriveBytes bytes{};
  DriveDatagram out;
  a.make(0, 0, 0, 0, true, bytes);
  const DriveBytes a1 = bytes;
  ASSERT_EQ(rx.accept(a1, 100, out), DriveResult::fresh);
  b.make(0, 0, 0, 0, true, bytes);
  // Just under the switch time after a's last: refused; just over: adopted.
  EXPECT_EQ(rx.accept(bytes, 100 + kSwitchNs - 1, out), DriveResult::wrong_session);
  EXPECT_EQ(rx.session(), 1U);
  b.make(0, 0, 0, 0, true, bytes);
  EXPECT_EQ(rx.accept(bytes, 100 + kSwitchNs, out), DriveResult::fresh);
  EXPECT_EQ(rx.session(), 2U);
  // a's recorded datagram, replayed long after: the replaced session is never taken again.
  EXPECT_EQ(rx.accept(a1, 100 * kSwitchNs, out), DriveResult::retired_session);
  c.make(0, 0, 0, 0, true, bytes);
  EXPECT_EQ(rx.accept(bytes, 100 * kSwitchNs + 1, out), DriveResult::fresh) << "b went quiet";
  EXPECT_EQ(rx.count(DriveResult::wrong_session), 1U);
  EXPECT_EQ(rx.count(DriveResult::retired_session), 1U);
}

TEST(DriveReceiver, ASessionsSequenceStartsWhereItsFirstDatagramIs) {
  DriveReceiver rx(key(1), kSwitchNs);
  DriveDatagram d = sample();
  DriveDatagram out;
  d.sequence = 1000;
  ASSERT_EQ(rx.accept(encoded(d, key(1)), 1, out), DriveResult::fresh);
  d.sequence = 1001;
  EXPECT_EQ(rx.accept(encoded(d, key(1)), 2, out), DriveResult::fresh);
  d.sequence = 5000;  // a gap: datagrams lost on the way
  EXPECT_EQ(rx.accept(encoded(d, key(1)), 3, out), DriveResult::fresh);
  d.sequence = 4999;
  EXPECT_EQ(rx.accept(encoded(d, key(1)), 4, out), DriveResult::old_sequence);
}

TEST(ManualDrive, WithoutTheDeadmanTheStickBrakesFullyAndKeepsItsSteering) {
  DriveDatagram d = sample();
  ManualDrive m = manual_drive_of(d);
  EXPECT_EQ(m.steering, -0.25F);
  EXPECT_EQ(m.throttle, 0.5F);
  EXPECT_EQ(m.brake, 0.125F);
  d.deadman_held = false;
  m = manual_drive_of(d);
  EXPECT_EQ(m.steering, -0.25F);
  EXPECT_EQ(m.throttle, 0.0F);
  EXPECT_EQ(m.brake, 1.0F);
}

TEST(DriveSender, SequencesRiseByOneFromOneInItsSession) {
  DriveSender tx(key(1), 77);
  DriveBytes b{};
  DriveDatagram out;
  for (std::uint64_t i = 1; i <= 3; ++i) {
    tx.make(static_cast<std::int64_t>(i) * 50, 0, 0, 0, false, b);
    ASSERT_EQ(decode_drive(b, key(1), out), DriveResult::fresh);
    EXPECT_EQ(out.sequence, i);
    EXPECT_EQ(out.session_id, 77U);
    EXPECT_EQ(out.send_time_ns, static_cast<std::int64_t>(i) * 50);
    EXPECT_FALSE(out.deadman_held);
  }
  EXPECT_EQ(tx.sent(), 3U);
}

}  // namespace
}  // namespace fsae::basestation
