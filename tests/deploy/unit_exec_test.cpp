// The watchdog's unit run as the service manager runs it: its ExecStart command line (the
// installed paths mapped to this tree), NOTIFY_SOCKET at a socket this test owns and
// WATCHDOG_USEC from its WatchdogSec=. It must say READY=1, keep pinging WATCHDOG=1 while its
// cycle runs, and, killed and restarted (Restart=on-failure) after being armed, come up in Off
// with the relay open: a restart never re-arms the car. Its log names the states.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "deploy/notify/notify_message.hpp"
#include "tests/deploy/service_run.hpp"
#include "tests/safety/process_rig.hpp"

namespace fsae::deploy::test {
namespace {

using safety::State;
using safety::test::ProcessRig;

const std::string kUnit = std::string(FSAE_DEPLOY_DIR) + "/systemd/fsae-watchdog.service";

// ExecStart with /usr/bin/X -> the built X and /etc/fsae-auto/F -> deploy/etc/F, then the rig's
// hardware stand-ins (simulated GPIO bank, loopback port, a private segment and key), which on
// the car are the conffile's values.
std::vector<std::string> unit_command(const ProcessRig& rig) {
  EXPECT_EQ(exec_start_argv(kUnit).at(0), "/usr/bin/fsae-watchdog");
  std::vector<std::string> argv = mapped_exec_start(kUnit, FSAE_WATCHDOG_BIN);
  const std::vector<std::string> rig_args =
      rig.watchdog_args({"--set", "drivers.gpio.backend=sim"});
  argv.insert(argv.end(), rig_args.begin() + 1, rig_args.end());
  return argv;
}

TEST(WatchdogUnit, ReadyPingsAndARestartComesUpInOffNotArmed) {
  const auto keys = service_keys(kUnit);
  ASSERT_EQ(keys.at("Type"), "notify");
  ASSERT_EQ(keys.at("Restart"), "on-failure");
  const long long watchdog_usec = span_usec(keys.at("WatchdogSec"));
  ProcessRig rig;
  NotifyReceiver rx((rig.dir / "notify").string());
  // What systemd sets for a Type=notify unit with WatchdogSec= (WATCHDOG_PID is the main pid,
  // unknown before the fork, so it is left out: the process then takes the ping as its own).
  const std::vector<std::string> env = {"NOTIFY_SOCKET=" + rx.path(),
                                        "WATCHDOG_USEC=" + std::to_string(watchdog_usec)};
  const int ping_limit_ms = static_cast<int>(watchdog_usec / 1000) * 3;

  rig.watchdog = spawn_as_service(unit_command(rig), env, rig.log);
  ASSERT_TRUE(saw_from(rx, rig.watchdog.pid, "READY", 1, 10000)) << rig.log_text();
  ASSERT_TRUE(saw_from(rx, rig.watchdog.pid, "WATCHDOG", 2, 2 * ping_limit_ms)) << rig.log_text();
  rig.shm.emplace(ipc::ShmObject<msg::SafetyShm>::attach(rig.shm_name, std::chrono::seconds(5)));
  rig.control = safety::test::spawn_control(safety::test::ControlWriter::standin, FSAE_STANDIN_BIN,
                                            rig.shm_name, rig.log);
  rig.base = safety::test::spawn(
      rig.base_args({"--set", "basestation.stop_line=stop_button", "--no-ui"}), rig.log, true);
  ASSERT_TRUE(rig.base.type("Ay"));
  ASSERT_TRUE(rig.arm_to_ready()) << rig.log_text();
  ASSERT_TRUE(rig.status().relay_closed);
  // Item 6: the log names the states (the drain writes within its 20 ms poll; wait for it
  // before the kill, which would lose what is still in the ring).
  EXPECT_TRUE(safety::test::wait_until([&] {
    return rig.log_text().find("state arming -> ready") != std::string::npos;
  })) << rig.log_text();
  EXPECT_NE(rig.log_text().find("state off -> arming (trip reason none, causes none)"),
            std::string::npos);

  // Killed (a crash, or systemd's watchdog kill) and restarted as Restart=on-failure does.
  rig.watchdog.kill_and_reap();
  rig.watchdog = spawn_as_service(unit_command(rig), env, rig.log);
  ASSERT_TRUE(saw_from(rx, rig.watchdog.pid, "READY", 1, 10000)) << rig.log_text();
  rig.shm.emplace(ipc::ShmObject<msg::SafetyShm>::attach(rig.shm_name, std::chrono::seconds(5)));
  ASSERT_TRUE(safety::test::wait_until([&] {
    const msg::WatchdogStatus s = rig.status();
    return s.watchdog_pid == rig.watchdog.pid && s.cycles >= 100;  // half a second at 200 Hz
  })) << rig.log_text();
  const msg::WatchdogStatus s = rig.status();
  EXPECT_EQ(static_cast<State>(s.state), State::off)
      << safety::to_string(static_cast<State>(s.state));
  EXPECT_EQ(static_cast<safety::ArmStep>(s.arm_step), safety::ArmStep::idle);
  EXPECT_FALSE(s.relay_closed);
  EXPECT_TRUE(safety::test::wait_until([&] { return rig.brake(); }));
  EXPECT_TRUE(saw_from(rx, rig.watchdog.pid, "WATCHDOG", 1, ping_limit_ms)) << rig.log_text();
}

}  // namespace
}  // namespace fsae::deploy::test
