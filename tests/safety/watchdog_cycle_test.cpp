// Watchdog::cycle against real loopback UDP, the simulated GPIO bank and the real segment.
#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "rt/alloc_guard.hpp"
#include "safety/watchdog/watchdog_loop.hpp"
#include "tests/safety/processes.hpp"
#include "tests/safety/watchdog_rig.hpp"

namespace fsae::safety::test {
namespace {

constexpr std::int64_t kMs = 1'000'000;

TEST(SafetyWatchdog, StartsSafeAndSyncsWithTheBase) {
  WatchdogRig r;
  // Before the first cycle the lines already sit at their safe levels.
  EXPECT_FALSE(r.relay());
  EXPECT_TRUE(r.brake());
  r.cycle(5 * kMs);
  EXPECT_TRUE(r.base.car().received);  // the status answered the unsynced heartbeat
  EXPECT_EQ(r.wd->link().counters().of(RxResult::unsynced), 1U);
  r.cycle(5 * kMs);
  EXPECT_EQ(r.wd->link().counters().of(RxResult::heartbeat), 1U);
  EXPECT_TRUE(r.wd->supervisor().state().base_link_fresh);
  EXPECT_EQ(r.wd->supervisor().state().causes, 0U);
  EXPECT_EQ(r.base.car().rtt_ns, 0);  // scripted time: the reply left in the same instant
  EXPECT_EQ(r.base.car().last.status.link_quality_permille, 1000);
  EXPECT_EQ(r.wd->control_process(), ControlProcess::running);
}

TEST(SafetyWatchdog, TheStatusCarriesTheRoundTripTheBaseReports) {
  WatchdogRig r;
  r.cycle(5 * kMs);
  r.cycle(5 * kMs);
  // A reply that reaches the base 3 ms after its heartbeat left.
  r.now += 5 * kMs;
  r.heartbeat(0);
  r.wd->cycle(r.now);
  r.now += 3 * kMs;
  (void)r.pump_status();
  ASSERT_EQ(r.base.car().rtt_ns, 3 * kMs);
  r.cycle(5 * kMs);
  msg::WatchdogStatus st{};
  ASSERT_TRUE(r.shm->watchdog.try_load(st));
  EXPECT_EQ(st.link_rtt_ns, 3 * kMs);
}

TEST(SafetyWatchdog, AliveLineTogglesEveryCycle) {
  WatchdogRig r;
  bool last = r.hw.active(Lines::alive);
  for (int i = 0; i < 10; ++i) {
    r.cycle(5 * kMs);
    const bool now = r.hw.active(Lines::alive);
    EXPECT_NE(now, last);
    last = now;
  }
}

TEST(SafetyWatchdog, ArmsOnThePanelDrivesAndStopsOnBaseStop) {
  WatchdogRig r;
  r.to_driving();
  ASSERT_EQ(r.state(), State::driving);
  EXPECT_TRUE(r.relay());
  EXPECT_FALSE(r.brake());
  msg::WatchdogStatus st{};
  ASSERT_TRUE(r.shm->watchdog.try_load(st));
  EXPECT_EQ(st.state, static_cast<std::uint8_t>(State::driving));
  EXPECT_EQ(st.driving_allowed, 1);
  EXPECT_EQ(st.version, msg::WatchdogStatus::kVersion);
  r.now += kMs;
  r.write_control();
  r.stop();
  r.wd->cycle(r.now);
  EXPECT_EQ(r.state(), State::emergency);
  EXPECT_EQ(r.wd->supervisor().state().trip_reason, TripReason::base_stop);
  EXPECT_TRUE(r.brake());
  EXPECT_FALSE(r.relay());
  EXPECT_TRUE(r.hw.active(Lines::alarm));
  ASSERT_TRUE(r.shm->watchdog.try_load(st));
  EXPECT_EQ(st.trip_reason, static_cast<std::uint8_t>(TripReason::base_stop));
  EXPECT_EQ(st.state_since_ns, r.now);
  EXPECT_EQ(st.brake_applied, 1);
  (void)r.pump_status();
  EXPECT_EQ(r.base.car().last.status.trip_reason, static_cast<std::uint8_t>(TripReason::base_stop));
}

TEST(SafetyWatchdog, DashEstopOnTheBankTrips) {
  WatchdogRig r;
  r.to_driving();
  r.press(Lines::estop, true);
  r.cycle(5 * kMs);
  EXPECT_EQ(r.wd->supervisor().state().trip_reason, TripReason::dash_estop);
  EXPECT_TRUE(r.brake());
}

TEST(SafetyWatchdog, FrozenControlCounterTrips) {
  WatchdogRig r;
  r.to_driving();
  r.control_alive = false;
  for (int i = 0; i < 6; ++i) r.cycle(5 * kMs);  // 30 ms: the timeout itself
  EXPECT_EQ(r.state(), State::driving);
  r.cycle(5 * kMs);
  EXPECT_EQ(r.state(), State::emergency);
  EXPECT_EQ(r.wd->supervisor().state().trip_reason, TripReason::control_frozen);
}

TEST(SafetyWatchdog, HeartbeatLossTripsAfterTheTimeout) {
  WatchdogRig r;
  r.to_driving();  // its last cycle read a heartbeat sent in the same instant
  const std::int64_t last = r.now;
  for (int i = 0; i < 39; ++i) {  // 195 ms with no base datagram
    r.now += 5 * kMs;
    r.write_control();
    r.wd->cycle(r.now);
  }
  EXPECT_EQ(r.state(), State::driving);
  r.now += 5 * kMs;  // 200 ms: the timeout has passed, this cycle trips
  r.write_control();
  r.wd->cycle(r.now);
  EXPECT_EQ(r.state(), State::emergency);
  EXPECT_EQ(r.wd->supervisor().state().trip_reason, TripReason::base_link_lost);
  EXPECT_EQ(r.wd->supervisor().state().state_since_ns - last, 200 * kMs);
}

// A heartbeat taken between cycles counts from its arrival: the trip comes at the first cycle
// at or after arrival + 200 ms, not one cycle after the cycle that would have read it.
TEST(SafetyWatchdog, HeartbeatTimeoutRunsFromTheArrivalNotTheNextCycle) {
  WatchdogRig r;
  r.to_driving();
  const std::int64_t arrival = r.now + 1'300'000;  // 1.3 ms after that cycle
  r.heartbeat(r.base_flags);
  r.wd->receive(arrival);
  EXPECT_EQ(r.wd->link().base_inputs().last_heartbeat_ns, arrival);
  const auto cycle_at = [&](std::int64_t t) {
    r.now = t;
    r.write_control();
    r.wd->cycle(r.now);
  };
  for (std::int64_t t = r.now + 5 * kMs; t < arrival + 200 * kMs; t += 5 * kMs) cycle_at(t);
  cycle_at(arrival + 200 * kMs - 1);  // 1 ns under the timeout: never earlier
  EXPECT_EQ(r.state(), State::driving);
  cycle_at(arrival + 200 * kMs);  // exactly the timeout after the arrival
  EXPECT_EQ(r.state(), State::emergency);
  EXPECT_EQ(r.wd->supervisor().state().trip_reason, TripReason::base_link_lost);
  msg::WatchdogStatus st{};
  ASSERT_TRUE(r.shm->watchdog.try_load(st));
  EXPECT_EQ(st.last_heartbeat_ns, arrival);
  EXPECT_EQ(st.state_since_ns, arrival + 200 * kMs);
  EXPECT_EQ(st.link_by_result[static_cast<std::size_t>(RxResult::heartbeat)],
            r.wd->link().counters().of(RxResult::heartbeat));
}

// Between two cycles at most max_datagrams_per_cycle (64) datagrams are read, and a wake-up
// that finds none uses one up too, so nothing can keep the loop from its release.
TEST(SafetyWatchdog, ReceiveBetweenCyclesIsBoundedPerInterval) {
  WatchdogRig r;
  r.cycle(5 * kMs);
  Bytes junk{};
  junk.fill(0x22);
  for (int i = 0; i < 70; ++i) r.send(junk);
  r.wd->receive(r.now + kMs);
  EXPECT_EQ(r.wd->link().counters().of(RxResult::bad_mac), 64U);
  EXPECT_FALSE(r.wd->receive_budget_left());
  r.now += 5 * kMs;
  r.write_control();
  r.wd->cycle(r.now);  // the budget was spent: the rest waits for the next interval
  EXPECT_EQ(r.wd->link().counters().of(RxResult::bad_mac), 64U);
  EXPECT_TRUE(r.wd->receive_budget_left());
  r.now += 5 * kMs;
  r.write_control();
  r.wd->cycle(r.now);
  EXPECT_EQ(r.wd->link().counters().of(RxResult::bad_mac), 70U);
  for (int i = 0; i < 64; ++i) r.wd->receive(r.now + kMs);  // nothing waiting
  EXPECT_FALSE(r.wd->receive_budget_left());
}

// The real loop in a thread on real time: a heartbeat sent while it waits between cycles is
// stamped with its arrival, which is never before it was sent.
TEST(SafetyWatchdog, LoopTakesDatagramsAsTheyArrive) {
  WatchdogRig r;
  std::atomic<bool> stop{false};
  rt::LoopAccounting accounting(5 * kMs, 1000);
  std::thread loop([&] {
    run_watchdog_loop_blocking(*r.wd, r.car_socket.fd(), accounting, rt::monotonic_now_ns(), stop);
  });
  const auto status = [&] {
    msg::WatchdogStatus st{};
    (void)r.shm->watchdog.try_load(st);
    return st;
  };
  // Only heartbeats sent after the base learned the car's session can be accepted.
  std::int64_t first_synced_ns = 0;
  const bool accepted = wait_until([&] {
    r.now = rt::monotonic_now_ns();
    r.write_control();
    if (status().last_heartbeat_ns != 0) return true;
    (void)r.pump_status();  // the first heartbeat is unsynced; its reply syncs the next
    if (first_synced_ns == 0 && r.base.car().received) first_synced_ns = rt::monotonic_now_ns();
    r.heartbeat(flags::arm_enable);
    std::this_thread::sleep_for(std::chrono::milliseconds(7));
    return false;
  });
  stop = true;
  loop.join();
  ASSERT_TRUE(accepted);
  const msg::WatchdogStatus st = status();
  ASSERT_NE(first_synced_ns, 0);
  EXPECT_GE(st.last_heartbeat_ns, first_synced_ns);
  EXPECT_GT(st.cycles, 0U);
  EXPECT_GE(r.wd->link().counters().of(RxResult::heartbeat), 1U);
}

TEST(SafetyWatchdog, GarbageAndOversizedDatagramsAreCounted) {
  WatchdogRig r;
  r.cycle(5 * kMs);
  std::vector<std::uint8_t> big(500, 0xAB);
  ASSERT_TRUE(r.base_socket.send_to(r.car_addr, big));
  std::array<std::uint8_t, 1> empty{};
  ASSERT_TRUE(r.base_socket.send_to(r.car_addr, std::span(empty.data(), 0)));
  Bytes junk{};
  junk.fill(0x11);
  ASSERT_TRUE(r.base_socket.send_to(r.car_addr, junk));
  r.cycle(5 * kMs);
  const LinkCounters& c = r.wd->link().counters();
  EXPECT_EQ(c.of(RxResult::oversized), 1U);
  EXPECT_EQ(c.of(RxResult::truncated), 1U);
  EXPECT_EQ(c.of(RxResult::bad_mac), 1U);
  EXPECT_EQ(c.of(RxResult::heartbeat), 1U);
}

TEST(SafetyWatchdog, MissingLineIsNamedAtStartUp) {
  WatchdogRig r;
  WatchdogParams p = r.params;
  p.alarm_line = "siren";
  try {
    Watchdog w(fast_config(), p, r.gpio, r.key, 1, r.car_socket, r.chip, *r.shm);
    FAIL() << "expected GpioError";
  } catch (const drivers::gpio::GpioError& e) {
    EXPECT_NE(std::string(e.what()).find("watchdog.alarm_line = 'siren'"), std::string::npos)
        << e.what();
  }
  p = r.params;
  p.arm_line = "alarm";  // an output where an input is needed
  EXPECT_THROW(Watchdog(fast_config(), p, r.gpio, r.key, 1, r.car_socket, r.chip, *r.shm),
               drivers::gpio::GpioError);
}

TEST(SafetyWatchdog, CycleIsAllocationFree) {
  WatchdogRig r;
  for (int i = 0; i < 20; ++i) r.cycle(5 * kMs);
  ASSERT_TRUE(rt::alloc_counting_active());
  // Prepare every datagram first: only the watchdog's cycle is measured.
  std::vector<Bytes> hb(200);
  for (auto& b : hb) {
    r.now += 5 * kMs;
    r.base.heartbeat(r.now, flags::arm_enable, b);
  }
  r.now -= 200 * 5 * kMs;
  const rt::HeapCalls before = rt::thread_heap_calls();
  for (const auto& b : hb) {
    r.now += 5 * kMs;
    r.write_control();
    (void)r.base_socket.send_to(r.car_addr, b);
    r.wd->receive(r.now - kMs);
    r.wd->cycle(r.now);
  }
  const rt::HeapCalls used = rt::thread_heap_calls() - before;
  EXPECT_EQ(used.total(), 0U);
  EXPECT_GT(r.wd->counters().replies_sent, 200U);
}

}  // namespace
}  // namespace fsae::safety::test
