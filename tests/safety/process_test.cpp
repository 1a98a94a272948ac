// fsae-watchdog and fsae-basestation as real processes on loopback, the simulated GPIO banks
// as the safety hardware. Reaction times are printed, not asserted tightly (shared VM); the
// bounds asserted are the safety ones (it trips, for the right reason, and never early).
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "tests/safety/process_rig.hpp"

namespace fsae::safety::test {
namespace {

using namespace std::chrono_literals;

double ms_since(std::int64_t t0) {
  return static_cast<double>(rt::monotonic_now_ns() - t0) / 1e6;
}

TEST(SafetyProcess, BasestationStopButtonTripsTheWatchdogAndAppliesTheBrake) {
  ProcessRig r;
  // This test is about the button, and it sits 5 s in Ready: at the shipped 200 ms link timeout
  // a base station stalled by a loaded machine trips base_link_lost first (CI, 2026-12-21,
  // ASan beside the TSan build). The timeout itself is tested by BasestationDeath... below.
  r.watchdog_extra = {"--set", "safety.base_timeout_s=2.0"};
  r.start_all();
  ASSERT_TRUE(r.arm_to_ready()) << r.log_text();
  EXPECT_TRUE(r.car.active(Lines::relay));
  EXPECT_TRUE(r.brake());
  std::this_thread::sleep_for(5100ms);  // the rule's 5 s in Ready
  ASSERT_TRUE(r.base.type("Gy"));
  ASSERT_TRUE(wait_until([&] { return r.state() == State::driving; })) << r.log_text();
  ASSERT_TRUE(wait_until([&] { return !r.brake(); }));
  EXPECT_TRUE(r.car.active(Lines::relay));
  const std::int64_t t0 = rt::monotonic_now_ns();
  (void)r.base_hw.drive(0, false);  // the big red button on the base-station PC
  ASSERT_TRUE(wait_until([&] { return r.brake(); }));
  const double reaction_ms = ms_since(t0);
  std::printf("base-station GPIO STOP -> brake applied (release line dropped): %.2f ms\n",
              reaction_ms);
  EXPECT_LT(reaction_ms, 1000.0);
  EXPECT_FALSE(r.car.active(Lines::relay));
  const msg::WatchdogStatus s = r.status();
  EXPECT_EQ(static_cast<State>(s.state), State::emergency);
  EXPECT_EQ(static_cast<TripReason>(s.trip_reason), TripReason::base_stop);
}

TEST(SafetyProcess, StopCommandFromAnotherProcessTrips) {
  ProcessRig r;
  r.start_all();
  ASSERT_TRUE(r.arm_to_ready()) << r.log_text();
  Child stop = spawn(r.base_args({"stop"}), r.log);
  ASSERT_TRUE(wait_until([&] { return r.state() == State::emergency; })) << r.log_text();
  EXPECT_EQ(static_cast<TripReason>(r.status().trip_reason), TripReason::base_stop);
  EXPECT_FALSE(r.car.active(Lines::relay));
  EXPECT_EQ(stop.wait_exit(), 0) << r.log_text();
}

TEST(SafetyProcess, KilledStoppedAndFrozenControlAreToldApart) {
  struct Case {
    int signal;
    TripReason reason;
  };
  for (const Case c :
       {Case{SIGKILL, TripReason::control_dead}, Case{SIGSTOP, TripReason::control_stopped},
        Case{SIGUSR1, TripReason::control_frozen}}) {
    ProcessRig r;  // the reasons are told apart, not timed (the rig's relaxed timeouts)
    r.start_all();
    ASSERT_TRUE(r.arm_to_ready()) << r.log_text();
    const std::int64_t t0 = rt::monotonic_now_ns();
    r.control.signal(c.signal);
    ASSERT_TRUE(wait_until([&] { return !r.car.active(Lines::relay); })) << r.log_text();
    std::printf("control %s -> trip relay open: %.2f ms\n", to_string(c.reason), ms_since(t0));
    EXPECT_EQ(static_cast<TripReason>(r.status().trip_reason), c.reason);
    if (c.signal == SIGSTOP) r.control.signal(SIGCONT);
  }
}

// The real control process, not the stand-in: its loop's heartbeat lets the car arm, and its
// death or a stop trips for that reason.
TEST(SafetyProcess, FsaeControlLoopHeartbeatArmsAndItsDeathOrStopTrips) {
  for (const auto& [signal, reason] : {std::pair{SIGKILL, TripReason::control_dead},
                                       std::pair{SIGSTOP, TripReason::control_stopped}}) {
    ProcessRig r;
    r.start_all(ControlWriter::fsae_control);
    ASSERT_TRUE(r.arm_to_ready()) << r.log_text();
    EXPECT_EQ(static_cast<ControlProcess>(r.status().control_process), ControlProcess::running);
    const std::int64_t t0 = rt::monotonic_now_ns();
    r.control.signal(signal);
    ASSERT_TRUE(wait_until([&] { return !r.car.active(Lines::relay); })) << r.log_text();
    std::printf("fsae-control %s -> trip relay open: %.2f ms\n", to_string(reason), ms_since(t0));
    EXPECT_EQ(static_cast<TripReason>(r.status().trip_reason), reason);
    if (signal == SIGSTOP) r.control.signal(SIGCONT);
  }
}

TEST(SafetyProcess, BasestationDeathTripsAfterTheHeartbeatTimeoutNotBefore) {
  ProcessRig r;
  r.start_all();
  ASSERT_TRUE(r.arm_to_ready()) << r.log_text();
  const std::int64_t t0 = rt::monotonic_now_ns();
  r.base.kill_and_reap();
  ASSERT_TRUE(wait_until([&] { return r.state() == State::emergency; }));
  const double reaction_ms = ms_since(t0);
  const msg::WatchdogStatus st = r.status();
  // "Not before" runs from the newest heartbeat's arrival as the watchdog recorded it: from the
  // kill it depends on how long before it the base station last sent (a loaded machine delays
  // the sender, and the trip then comes less than 150 ms after the kill, correctly).
  const double silence_ms = static_cast<double>(st.state_since_ns - st.last_heartbeat_ns) / 1e6;
  std::printf(
      "base station killed -> trip: %.2f ms after the kill, %.2f ms after the last "
      "heartbeat (timeout 200 ms)\n",
      reaction_ms, silence_ms);
  EXPECT_EQ(static_cast<TripReason>(st.trip_reason), TripReason::base_link_lost);
  ASSERT_NE(st.last_heartbeat_ns, 0);
  EXPECT_GE(silence_ms, 200.0);
}

TEST(SafetyProcess, WatchdogExitOpensTheRelay) {
  ProcessRig r;
  r.start_all();
  ASSERT_TRUE(r.arm_to_ready()) << r.log_text();
  r.watchdog.signal(SIGTERM);
  EXPECT_EQ(r.watchdog.wait_exit(), 0) << r.log_text();
  EXPECT_FALSE(r.car.active(Lines::relay));
  EXPECT_TRUE(r.brake());
}

// A rig that dies without its destructors (SIGKILL, a runner's timeout) takes its programs with
// it: here a process that spawned `sleep` and was killed, and the sleep is gone too.
TEST(SafetyProcess, ASpawnedProgramDiesWithTheProcessThatSpawnedIt) {
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  const pid_t rig = ::fork();
  ASSERT_GE(rig, 0);
  if (rig == 0) {
    Child c = spawn({"/bin/sleep", "30"}, "/dev/null");
    const pid_t pid = c.pid;
    (void)!::write(fds[1], &pid, sizeof pid);
    for (;;) ::pause();  // killed below, its Child never destroyed
  }
  ::close(fds[1]);
  pid_t sleeper = -1;
  ASSERT_EQ(::read(fds[0], &sleeper, sizeof sleeper), static_cast<ssize_t>(sizeof sleeper));
  ::close(fds[0]);
  ASSERT_GT(sleeper, 0);
  EXPECT_EQ(::kill(sleeper, 0), 0) << "running while its rig is";
  ::kill(rig, SIGKILL);
  ASSERT_EQ(::waitpid(rig, nullptr, 0), rig);
  // Gone, or a zombie until whoever adopted it reaps it: either way no longer running.
  const auto running = [sleeper] {
    std::ifstream stat("/proc/" + std::to_string(sleeper) + "/stat");
    std::string pid, comm, state;
    return static_cast<bool>(stat >> pid >> comm >> state) && state != "Z";
  };
  EXPECT_TRUE(wait_until([&] { return !running(); }, std::chrono::milliseconds(5000)));
}

TEST(SafetyProcess, StartUpErrorsAreNamed) {
  ProcessRig r;
  Child bad_key = spawn(r.watchdog_args({"--set", "watchdog.key_file=/nonexistent/k"}), r.log);
  EXPECT_EQ(bad_key.wait_exit(), 1);
  EXPECT_NE(r.log_text().find("key file '/nonexistent/k': missing"), std::string::npos)
      << r.log_text();
  Child bad_value = spawn(r.watchdog_args({"--set", "safety.ready_delay_s=4"}), r.log);
  EXPECT_EQ(bad_value.wait_exit(), 2);
  EXPECT_NE(r.log_text().find("safety.ready_delay_s"), std::string::npos) << r.log_text();
  Child print = spawn({FSAE_WATCHDOG_BIN, "--print-config"}, r.log);
  EXPECT_EQ(print.wait_exit(), 0);
  EXPECT_NE(r.log_text().find("[watchdog]"), std::string::npos);
  Child base_print = spawn({FSAE_BASESTATION_BIN, "--print-config"}, r.log);
  EXPECT_EQ(base_print.wait_exit(), 0);
  EXPECT_NE(r.log_text().find("[basestation]"), std::string::npos);
  Child bad_line = spawn(r.base_args({"--set", "basestation.stop_line=nope"}), r.log);
  EXPECT_EQ(bad_line.wait_exit(), 1);
  EXPECT_NE(r.log_text().find("basestation.stop_line = 'nope'"), std::string::npos);
}

}  // namespace
}  // namespace fsae::safety::test
