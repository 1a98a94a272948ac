// The base station's end: sequence numbers, learning the car session, status acceptance, RTT.
#include <gtest/gtest.h>

#include "tests/safety/link_rig.hpp"

namespace fsae::safety::test {
namespace {

TEST(SafetyBaseLink, SequenceStrictlyIncreasesAcrossHeartbeatsAndStops) {
  LinkRig r;
  Datagram d;
  Bytes b = r.heartbeat(flags::go);
  ASSERT_EQ(decode(b, r.key, d), DecodeResult::ok);
  EXPECT_EQ(d.sequence, 1U);
  EXPECT_EQ(d.type, MessageType::heartbeat);
  EXPECT_EQ(d.session_id, kBaseSession);
  EXPECT_EQ(d.car_id, kCarId);
  EXPECT_EQ(d.send_time_ns, r.base_clock_ns);
  EXPECT_EQ(d.peer_session, 0U);  // car session not known yet
  b = r.stop();
  ASSERT_EQ(decode(b, r.key, d), DecodeResult::ok);
  EXPECT_EQ(d.sequence, 2U);
  EXPECT_EQ(d.type, MessageType::stop);
  EXPECT_EQ(d.flags, 0);
  EXPECT_EQ(r.base.sequence(), 2U);
  EXPECT_EQ(r.base.session(), kBaseSession);
}

TEST(SafetyBaseLink, StatusTeachesTheCarSessionAndGivesTheRoundTrip) {
  LinkRig r;
  ASSERT_EQ(r.deliver(r.heartbeat()), RxResult::unsynced);
  r.advance(3 * kLinkMs);
  StatusBody body;
  body.state = 2;
  body.trip_reason = 4;
  body.link_quality_permille = 950;
  ASSERT_EQ(r.reply(body), StatusResult::accepted);
  const CarStatus& car = r.base.car();
  EXPECT_TRUE(car.received);
  EXPECT_EQ(car.rtt_ns, 3 * kLinkMs);
  EXPECT_EQ(car.received_ns, r.base_clock_ns);
  EXPECT_EQ(car.last.status.state, 2);
  EXPECT_EQ(car.last.status.trip_reason, 4);
  EXPECT_EQ(car.last.status.link_quality_permille, 950);
  EXPECT_EQ(car.last.session_id, kCarSession);
  EXPECT_EQ(car.last.echo_sequence, 1U);
  Datagram d;
  ASSERT_EQ(decode(r.heartbeat(), r.key, d), DecodeResult::ok);
  EXPECT_EQ(d.peer_session, kCarSession);
  EXPECT_EQ(d.echo_sequence, car.last.sequence);
  EXPECT_EQ(d.echo_send_time_ns, car.last.send_time_ns);
  EXPECT_EQ(d.base_rtt_ns, 3 * kLinkMs) << "the heartbeat tells the car the round trip";
}

TEST(SafetyBaseLink, BeforeAnyStatusTheRoundTripIsNotMeasuredAndTheCarSaysSo) {
  LinkRig r;
  Datagram d;
  ASSERT_EQ(decode(r.stop(), r.key, d), DecodeResult::ok);
  EXPECT_EQ(d.base_rtt_ns, 0);
  EXPECT_EQ(r.car.base_rtt_ns(), 0);
  r.sync();
  r.advance(2 * kLinkMs);
  ASSERT_EQ(r.deliver(r.heartbeat()), RxResult::heartbeat);
  EXPECT_EQ(r.car.base_rtt_ns(), 0) << "the sync's reply left in the same instant";
  r.advance(4 * kLinkMs);
  ASSERT_EQ(r.reply(), StatusResult::accepted);
  EXPECT_EQ(r.car.base_rtt_ns(), 0) << "learnt only from the next heartbeat";
  ASSERT_EQ(r.deliver(r.heartbeat()), RxResult::heartbeat);
  EXPECT_EQ(r.car.base_rtt_ns(), 4 * kLinkMs);
}

// The smallest measured round trip, 1 ns, is sent as it is: only "not measured" (-1) and 0 are
// sent as 0 (a boundary the mutation check found untested: `rtt_ns > 1` passed every test).
TEST(SafetyBaseLink, TheSmallestMeasuredRoundTripIsSentAsItIs) {
  for (const std::int64_t rtt_ns : {std::int64_t{0}, std::int64_t{1}, std::int64_t{2}}) {
    LinkRig r;
    ASSERT_EQ(r.deliver(r.heartbeat()), RxResult::unsynced);
    r.advance(rtt_ns);
    ASSERT_EQ(r.reply(), StatusResult::accepted);
    ASSERT_EQ(r.base.car().rtt_ns, rtt_ns);
    Datagram d;
    ASSERT_EQ(decode(r.heartbeat(), r.key, d), DecodeResult::ok);
    EXPECT_EQ(d.base_rtt_ns, rtt_ns) << "round trip " << rtt_ns << " ns";
  }
}

TEST(SafetyBaseLink, ForeignOldAndMisaddressedStatusIsDropped) {
  LinkRig r;
  ASSERT_EQ(r.deliver(r.heartbeat()), RxResult::unsynced);
  Bytes first{};
  r.status.make(r.car_clock_ns, kBaseSession, 1, r.base_clock_ns, {}, first);
  ASSERT_EQ(r.base.accept_status(first, r.base_clock_ns), StatusResult::accepted);
  EXPECT_EQ(r.base.accept_status(first, r.base_clock_ns), StatusResult::dropped_old);
  Bytes foreign{};
  r.status.make(r.car_clock_ns, kBaseSession + 1, 1, 0, {}, foreign);
  EXPECT_EQ(r.base.accept_status(foreign, r.base_clock_ns), StatusResult::dropped_foreign);
  CarStatusSender other_car{r.key, kCarId + 1, kCarSession};
  Bytes misaddressed{};
  other_car.make(r.car_clock_ns, kBaseSession, 1, 0, {}, misaddressed);
  EXPECT_EQ(r.base.accept_status(misaddressed, r.base_clock_ns), StatusResult::dropped_addressing);
  EXPECT_EQ(r.base.accept_status(r.heartbeat(), r.base_clock_ns), StatusResult::dropped_addressing);
  Bytes corrupt{};
  r.status.make(r.car_clock_ns, kBaseSession, 1, 0, {}, corrupt);
  corrupt[20] ^= 4;
  EXPECT_EQ(r.base.accept_status(corrupt, r.base_clock_ns), StatusResult::dropped_decode);
  EXPECT_EQ(r.base.dropped(), 5U);
  // A newer status of the same car session is accepted; a rebooted car (new session) too.
  Bytes second{};
  r.status.make(r.car_clock_ns, kBaseSession, 2, r.base_clock_ns, {}, second);
  EXPECT_EQ(r.base.accept_status(second, r.base_clock_ns), StatusResult::accepted);
  CarStatusSender rebooted{r.key, kCarId, kCarSession + 1};
  Bytes after_reboot{};
  rebooted.make(r.car_clock_ns, kBaseSession, 3, r.base_clock_ns, {}, after_reboot);
  EXPECT_EQ(r.base.accept_status(after_reboot, r.base_clock_ns), StatusResult::accepted);
  EXPECT_EQ(r.base.car().last.session_id, kCarSession + 1);
}

}  // namespace
}  // namespace fsae::safety::test
