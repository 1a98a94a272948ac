// The car's link receiver against the IEC 61784-3 link errors: each is dropped and counted, and
// none changes what the supervisor sees.
#include <gtest/gtest.h>

#include "tests/safety/link_rig.hpp"

namespace fsae::safety::test {
namespace {

TEST(SafetyLink, NewSessionIsAdoptedOnlyOnceItEchoesTheCarSession) {
  LinkRig r;
  EXPECT_EQ(r.deliver(r.heartbeat(flags::go)), RxResult::unsynced);
  EXPECT_FALSE(r.car.base_inputs().heartbeat_seen);
  EXPECT_TRUE(r.car.echo().valid);
  EXPECT_EQ(r.car.echo().session, kBaseSession);
  EXPECT_EQ(r.car.echo().sequence, 1U);
  EXPECT_EQ(r.reply(), StatusResult::accepted);
  r.advance(50 * kLinkMs);
  EXPECT_EQ(r.deliver(r.heartbeat(flags::go | flags::arm_enable)), RxResult::heartbeat);
  const BaseInputs in = r.car.base_inputs();
  EXPECT_TRUE(in.heartbeat_seen);
  EXPECT_EQ(in.last_heartbeat_ns, r.car_clock_ns);
  EXPECT_TRUE(in.go);
  EXPECT_TRUE(in.arm_enable);
  EXPECT_FALSE(in.reset);
  EXPECT_FALSE(in.stop);
  EXPECT_EQ(in.requested_mode, Mode::driverless);
  EXPECT_EQ(r.car.session(), kBaseSession);
  EXPECT_EQ(r.car.car_session(), kCarSession);
  EXPECT_EQ(r.car.counters().of(RxResult::unsynced), 1U);
  EXPECT_EQ(r.car.counters().of(RxResult::heartbeat), 1U);
  EXPECT_EQ(r.car.counters().dropped(), 1U);
}

TEST(SafetyLink, FlagsMapToTheSupervisorInputs) {
  LinkRig r;
  r.sync();
  ASSERT_EQ(r.deliver(r.heartbeat(flags::reset | flags::human_on_board)), RxResult::heartbeat);
  EXPECT_TRUE(r.car.base_inputs().reset);
  EXPECT_FALSE(r.car.base_inputs().go);
  EXPECT_EQ(r.car.base_inputs().requested_mode, Mode::human_on_board);
  EXPECT_FALSE(r.car.base_inputs().arm_enable);
  // The sender masks undefined bits instead of producing a malformed datagram.
  ASSERT_EQ(r.deliver(r.heartbeat(0xFFF0)), RxResult::heartbeat);
  EXPECT_FALSE(r.car.base_inputs().reset);
}

TEST(SafetyLink, LengthMacCarAndTypeErrorsAreDroppedAndCounted) {
  LinkRig r;
  r.sync();
  ASSERT_EQ(r.deliver(r.heartbeat(flags::go)), RxResult::heartbeat);
  const BaseInputs before = r.car.base_inputs();
  Bytes good = r.heartbeat(0);
  EXPECT_EQ(r.car.accept(std::span(good.data(), 10), r.car_clock_ns), RxResult::truncated);
  std::vector<std::uint8_t> longer(good.begin(), good.end());
  longer.resize(200);
  EXPECT_EQ(r.car.accept(longer, r.car_clock_ns), RxResult::oversized);
  Bytes corrupt = good;
  corrupt[30] ^= 0x01;
  EXPECT_EQ(r.deliver(corrupt), RxResult::bad_mac);
  Bytes bad_version = good;
  bad_version[4] = 9;
  reseal(bad_version, r.key);
  EXPECT_EQ(r.deliver(bad_version), RxResult::malformed);
  BaseLink other_car{r.key, kCarId + 1, kBaseSession};
  Bytes wrong_car{};
  other_car.heartbeat(r.base_clock_ns, 0, wrong_car);
  EXPECT_EQ(r.deliver(wrong_car), RxResult::wrong_car);
  BaseLink masquerade{test_key(9), kCarId, kBaseSession};
  Bytes forged{};
  masquerade.heartbeat(r.base_clock_ns, 0, forged);
  EXPECT_EQ(r.deliver(forged), RxResult::bad_mac);
  Bytes reflected{};
  r.status.make(r.car_clock_ns, kBaseSession, 1, 0, {}, reflected);
  EXPECT_EQ(r.deliver(reflected), RxResult::wrong_type);
  const BaseInputs after = r.car.base_inputs();
  EXPECT_EQ(after.last_heartbeat_ns, before.last_heartbeat_ns);
  EXPECT_TRUE(after.go);  // none of them carried go=0 through
  const LinkCounters& c = r.car.counters();
  EXPECT_EQ(c.of(RxResult::truncated), 1U);
  EXPECT_EQ(c.of(RxResult::oversized), 1U);
  EXPECT_EQ(c.of(RxResult::bad_mac), 2U);
  EXPECT_EQ(c.of(RxResult::malformed), 1U);
  EXPECT_EQ(c.of(RxResult::wrong_car), 1U);
  EXPECT_EQ(c.of(RxResult::wrong_type), 1U);
  // The good one is still acceptable afterwards.
  EXPECT_EQ(r.deliver(good), RxResult::heartbeat);
}

TEST(SafetyLink, ReplayAndReorderAreDropped) {
  LinkRig r;
  r.sync();
  std::vector<Bytes> sent;
  for (int i = 0; i < 10; ++i) {
    sent.push_back(r.heartbeat(flags::go));
    r.advance(kLinkMs);
  }
  // Deliver 0..9 skipping 3 and 5; then the late ones.
  for (int i = 0; i < 10; ++i) {
    if (i == 3 || i == 5) continue;
    ASSERT_EQ(r.deliver(sent[static_cast<std::size_t>(i)]), RxResult::heartbeat) << i;
  }
  EXPECT_EQ(r.deliver(sent[9]), RxResult::replay);  // duplicate of the newest
  EXPECT_EQ(r.deliver(sent[4]), RxResult::replay);  // older, already seen
  EXPECT_EQ(r.deliver(sent[3]), RxResult::reorder);
  EXPECT_EQ(r.deliver(sent[5]), RxResult::reorder);
  EXPECT_EQ(r.deliver(sent[5]), RxResult::reorder);  // never accepted, so still a reorder
  EXPECT_EQ(r.car.counters().of(RxResult::replay), 2U);
  EXPECT_EQ(r.car.counters().of(RxResult::reorder), 3U);
}

TEST(SafetyLink, ReplayWindowEdge) {
  LinkRig r;
  r.sync();
  std::vector<Bytes> sent;
  for (std::uint64_t i = 0; i < LinkReceiver::kWindow + 4; ++i) {
    sent.push_back(r.heartbeat());
    r.advance(kLinkMs);
  }
  // Deliver only the first and the last two: the gap is never seen.
  ASSERT_EQ(r.deliver(sent[0]), RxResult::heartbeat);
  ASSERT_EQ(r.deliver(sent[sent.size() - 2]), RxResult::heartbeat);
  ASSERT_EQ(r.deliver(sent.back()), RxResult::heartbeat);
  const std::size_t n = sent.size();
  // Newest sequence S: S - 63 is in the window and unseen (reorder); S - 64 is outside
  // (replay, whatever it was); S - 65 was seen and is outside too.
  EXPECT_EQ(r.deliver(sent[n - 1 - (LinkReceiver::kWindow - 1)]), RxResult::reorder);
  EXPECT_EQ(r.deliver(sent[n - 1 - LinkReceiver::kWindow]), RxResult::replay);
  EXPECT_EQ(r.deliver(sent[0]), RxResult::replay);
  // Beyond the window it is a replay whatever the bit at (distance mod 64) would say: S - 66
  // was never seen, and S - 2 (bit 2 mod 64) was not seen either.
  ASSERT_GE(n, 68U);
  EXPECT_EQ(r.deliver(sent[n - 1 - 66]), RxResult::replay);
}

TEST(SafetyLink, SequenceJumpBeyondTheWindowForgetsOldBits) {
  LinkRig r;
  r.sync();
  Bytes first = r.heartbeat();
  ASSERT_EQ(r.deliver(first), RxResult::heartbeat);
  std::vector<Bytes> skipped;
  for (std::uint64_t i = 0; i < LinkReceiver::kWindow; ++i) skipped.push_back(r.heartbeat());
  Bytes far = r.heartbeat();
  ASSERT_EQ(r.deliver(far), RxResult::heartbeat);
  EXPECT_EQ(r.deliver(far), RxResult::replay);  // the newest is remembered after the jump
  // The skipped ones right below were never seen: reorder, not replay.
  EXPECT_EQ(r.deliver(skipped.back()), RxResult::reorder);
  EXPECT_EQ(r.deliver(skipped[1]), RxResult::reorder);
}

TEST(SafetyLink, JumpOfExactlyTheWindowForgetsTheOldBits) {
  LinkRig r;
  r.sync();
  for (int i = 0; i < 6; ++i) ASSERT_EQ(r.deliver(r.heartbeat()), RxResult::heartbeat);
  std::vector<Bytes> skipped;
  for (std::uint64_t i = 0; i + 1 < LinkReceiver::kWindow; ++i) skipped.push_back(r.heartbeat());
  ASSERT_EQ(r.deliver(r.heartbeat()), RxResult::heartbeat);  // exactly 64 ahead
  // The one just below was never seen, whatever the six before the jump left behind.
  EXPECT_EQ(r.deliver(skipped.back()), RxResult::reorder);
  EXPECT_EQ(r.deliver(skipped[skipped.size() - 3]), RxResult::reorder);
}

TEST(SafetyLink, FirstDatagramOfASessionIsRememberedAsSeen) {
  LinkRig r;
  ASSERT_EQ(r.deliver(r.heartbeat()), RxResult::unsynced);
  ASSERT_EQ(r.reply(), StatusResult::accepted);
  const Bytes first = r.heartbeat();
  ASSERT_EQ(r.deliver(first), RxResult::heartbeat);
  EXPECT_EQ(r.deliver(first), RxResult::replay);
}

TEST(SafetyLink, StaleBoundaryOnTheEchoedStatusTime) {
  LinkRig r;
  r.sync();  // the base now echoes the status sent at this car time
  const std::int64_t status_at = r.car_clock_ns;
  r.car_clock_ns = status_at + kMaxAge;
  EXPECT_EQ(r.deliver(r.heartbeat()), RxResult::heartbeat);
  r.car_clock_ns = status_at + kMaxAge + 1;
  EXPECT_EQ(r.deliver(r.heartbeat()), RxResult::stale);
  EXPECT_EQ(r.car.counters().of(RxResult::stale), 1U);
  // A fresh status reply makes the base's heartbeats fresh again.
  ASSERT_EQ(r.reply(), StatusResult::accepted);
  EXPECT_EQ(r.deliver(r.heartbeat()), RxResult::heartbeat);
}

TEST(SafetyLink, DelayedHeartbeatIsStaleWhateverItsSequence) {
  LinkRig r;
  r.sync();
  Bytes held = r.heartbeat(flags::go);  // an attacker holds this one back
  r.advance(kMaxAge + 1);
  EXPECT_EQ(r.deliver(held), RxResult::stale);
  EXPECT_FALSE(r.car.base_inputs().heartbeat_seen);
}

TEST(SafetyLink, FirstHeartbeatOfASessionIsCheckedForStalenessToo) {
  LinkRig r;
  ASSERT_EQ(r.deliver(r.heartbeat()), RxResult::unsynced);
  ASSERT_EQ(r.reply(), StatusResult::accepted);
  r.car_clock_ns += kMaxAge + 1;
  EXPECT_EQ(r.deliver(r.heartbeat()), RxResult::stale);
  EXPECT_NE(r.car.session(), kBaseSession);
}

TEST(SafetyLink, EchoFromTheFutureIsStale) {
  LinkRig r;
  ASSERT_EQ(r.deliver(r.heartbeat()), RxResult::unsynced);
  Bytes b{};
  r.status.make(r.car_clock_ns + 1, kBaseSession, 1, 0, {}, b);
  ASSERT_EQ(r.base.accept_status(b, r.base_clock_ns), StatusResult::accepted);
  EXPECT_EQ(r.deliver(r.heartbeat()), RxResult::stale);
  r.car_clock_ns += 1;
  EXPECT_EQ(r.deliver(r.heartbeat()), RxResult::heartbeat);
}

TEST(SafetyLink, StopIsHonouredFromTheSessionAndFromAnyOther) {
  LinkRig r;
  r.sync();
  ASSERT_EQ(r.deliver(r.heartbeat(flags::go)), RxResult::heartbeat);
  EXPECT_EQ(r.deliver(r.stop()), RxResult::stop);
  EXPECT_TRUE(r.car.base_inputs().stop);
  const std::int64_t last_hb = r.car.base_inputs().last_heartbeat_ns;
  r.advance(kLinkMs);
  EXPECT_EQ(r.car.base_inputs().last_heartbeat_ns, last_hb);  // a STOP is not a heartbeat
  r.car.consume_events();                                     // the supervisor has stepped with it
  ASSERT_EQ(r.deliver(r.heartbeat()), RxResult::heartbeat);
  EXPECT_FALSE(r.car.base_inputs().stop);
  // `fsae-basestation stop` from another process: its own, unsynced session.
  BaseLink side{r.key, kCarId, 0x5555};
  Bytes s{};
  side.stop(123, s);
  EXPECT_EQ(r.deliver(s), RxResult::stop);
  EXPECT_TRUE(r.car.base_inputs().stop);
  EXPECT_EQ(r.car.session(), kBaseSession);  // not adopted
  ASSERT_EQ(r.deliver(r.heartbeat()), RxResult::heartbeat);
}

TEST(SafetyLink, StopFollowedByAHeartbeatInOneBatchStillReachesTheStep) {
  LinkRig r;
  r.sync();
  BaseLink side{r.key, kCarId, 0x5555};
  Bytes s{};
  side.stop(1, s);
  ASSERT_EQ(r.deliver(s), RxResult::stop);
  ASSERT_EQ(r.deliver(r.heartbeat()), RxResult::heartbeat);
  EXPECT_TRUE(r.car.base_inputs().stop);
  r.car.consume_events();
  EXPECT_FALSE(r.car.base_inputs().stop);
  ASSERT_EQ(r.deliver(r.stop()), RxResult::stop);  // from the adopted session too
  ASSERT_EQ(r.deliver(r.heartbeat()), RxResult::heartbeat);
  EXPECT_TRUE(r.car.base_inputs().stop);
  r.car.consume_events();
  EXPECT_FALSE(r.car.base_inputs().stop);
}

TEST(SafetyLink, LateStopIsStillHonoured) {
  LinkRig r;
  r.sync();
  ASSERT_EQ(r.deliver(r.heartbeat()), RxResult::heartbeat);
  Bytes s = r.stop();
  r.car_clock_ns += 10 * kMaxAge;
  EXPECT_EQ(r.deliver(s), RxResult::stop);
  EXPECT_TRUE(r.car.base_inputs().stop);
}

TEST(SafetyLink, ReplacedSessionsCannotComeBack) {
  LinkRig r;
  r.sync();
  Bytes old_hb = r.heartbeat();
  ASSERT_EQ(r.deliver(old_hb), RxResult::heartbeat);
  Bytes old_stop = r.stop();
  // The base station restarts with a new session and syncs again.
  r.base = BaseLink{r.key, kCarId, kBaseSession + 1};
  r.sync();
  ASSERT_EQ(r.deliver(r.heartbeat()), RxResult::heartbeat);
  EXPECT_EQ(r.car.session(), kBaseSession + 1);
  EXPECT_EQ(r.deliver(old_hb), RxResult::replay);
  EXPECT_EQ(r.deliver(old_stop), RxResult::replay);
}

TEST(SafetyLink, RetiredSessionsAreRememberedUpToTheirLimit) {
  LinkRig r;
  std::vector<Bytes> first_of;
  for (std::uint64_t i = 0; i <= LinkReceiver::kRetiredSessions + 1; ++i) {
    r.base = BaseLink{r.key, kCarId, 1000 + i};
    r.sync();
    first_of.push_back(r.heartbeat());
    ASSERT_EQ(r.deliver(first_of.back()), RxResult::heartbeat);
  }
  // The 16 most recent replaced sessions are refused; the oldest has been forgotten and,
  // since it echoes this car boot's session, would be adopted again (a documented limit).
  const std::size_t n = first_of.size();
  for (std::size_t i = 1; i + 1 < n; ++i) {
    EXPECT_EQ(r.deliver(first_of[i]), RxResult::replay) << i;
  }
  EXPECT_EQ(r.deliver(first_of[0]), RxResult::heartbeat);
}

TEST(SafetyLink, RecordingsFromAnEarlierCarBootAreNeverAdopted) {
  LinkRig r;
  r.sync();
  Bytes recorded = r.heartbeat(flags::go);
  ASSERT_EQ(r.deliver(recorded), RxResult::heartbeat);
  // The car reboots: a new car session; the recording echoes the old one.
  LinkReceiver rebooted{r.key, receiver_config(), kCarSession + 1};
  EXPECT_EQ(rebooted.accept(recorded, r.car_clock_ns), RxResult::unsynced);
  EXPECT_FALSE(rebooted.base_inputs().heartbeat_seen);
}

TEST(SafetyLink, LinkQualityWindowHalvesAbove256) {
  LinkRig r;
  r.sync();
  ASSERT_EQ(r.deliver(r.heartbeat()), RxResult::heartbeat);  // 1 ok
  (void)r.heartbeat();                                       // 1 lost
  for (int i = 0; i < 254; ++i) ASSERT_EQ(r.deliver(r.heartbeat()), RxResult::heartbeat);
  EXPECT_EQ(r.car.link_quality_permille(), 996);  // 255 of 256: the window is not yet halved
  ASSERT_EQ(r.deliver(r.heartbeat()), RxResult::heartbeat);
  EXPECT_EQ(r.car.link_quality_permille(), 1000);  // 257 -> halved: 128 ok, 0 lost
}

TEST(SafetyLink, LinkQualityCountsGaps) {
  LinkRig r;
  EXPECT_EQ(r.car.link_quality_permille(), 0);
  r.sync();
  ASSERT_EQ(r.deliver(r.heartbeat()), RxResult::heartbeat);
  EXPECT_EQ(r.car.link_quality_permille(), 1000);
  (void)r.heartbeat();  // lost
  ASSERT_EQ(r.deliver(r.heartbeat()), RxResult::heartbeat);
  EXPECT_EQ(r.car.link_quality_permille(), 666);  // 2 of 3
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(r.deliver(r.heartbeat()), RxResult::heartbeat);
  EXPECT_GE(r.car.link_quality_permille(), 996);  // the loss ages out of the window
  for (int i = 0; i < 1000; ++i) {
    (void)r.heartbeat();
    ASSERT_EQ(r.deliver(r.heartbeat()), RxResult::heartbeat);
  }
  EXPECT_NEAR(r.car.link_quality_permille(), 500, 5);
}

}  // namespace
}  // namespace fsae::safety::test
