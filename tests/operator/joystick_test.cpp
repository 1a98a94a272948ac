// Driving from a joystick on the base-station PC (issue 14, Drive), all real processes: a
// second fsae-basestation reads "its joystick", a FIFO this test writes evdev records into,
// and sends signed drive datagrams to the real fsae-operator (operator.joystick_listen on
// loopback), which forwards them as manual_drive to the whole car's fsae-control (WholeCar:
// armed, GO, the simulator's truth). Its heartbeats go to a socket of this test, never to the
// car's watchdog, so the car's safety link is the CarRig's base station alone.
//
// One case, in order, because arming the whole car is most of its time: a base station with
// the wrong key is refused and never moves the car; the right one outside manual mode is
// refused by control; in manual mode without the dead-man it brakes; with it the car follows
// the stick; the stick's writer gone, datagrams stop, control's manual staleness brakes the
// car to rest, and the base station keeps heartbeating.
#include <gtest/gtest.h>
#include <linux/input.h>

#include <thread>

#include "tests/operator/joystick_rig.hpp"
#include "tests/operator/whole_car.hpp"

namespace fsae::op::test {
namespace {

using namespace std::chrono_literals;

std::uint64_t datagrams_waiting(safety::UdpSocket& s) {
  std::array<std::uint8_t, 256> b{};
  safety::UdpPeer from;
  std::size_t len = 0;
  std::uint64_t n = 0;
  while (s.try_receive(b, from, len)) ++n;
  return n;
}

TEST(Joystick, AWrongKeyIsRefusedTheRightOneDrivesInManualModeAndALostStickBrakes) {
  WholeCar w;
  Rig& op = w.op;
  mission::CarRig& car = w.car;
  ASSERT_TRUE(car.control_is_whole_job()) << car.control_refusal();
  op.use_control_shm(w.settings.control_shm);
  const int joystick_port = safety::test::free_udp_port();
  const std::string key = keygen(op.dir() / "joystick.key");
  const std::string wrong_key = keygen(op.dir() / "wrong.key");
  std::vector<std::string> sets = w.operator_sets();
  sets.push_back("operator.joystick_listen=127.0.0.1:" + std::to_string(joystick_port));
  sets.push_back("operator.joystick_key_file=" + key);
  ASSERT_NO_THROW(op.start_operator(sets));
  Console console(op.port());
  ASSERT_EQ(console.login(kPassword).status, 200);
  ASSERT_TRUE(eventually([&] { return fsae::test::estimate_ready(op.car_state()); }, 30s));
  ASSERT_TRUE(w.arm()) << car.why() << "\n" << car.describe();
  const auto joystick = [&] { return console.get("/api/joystick").json(); };
  ASSERT_EQ(joystick()["enabled"], true) << joystick().dump();
  EXPECT_EQ(Console(op.port()).get("/api/joystick").status, 401) << "not without a session";

  safety::UdpSocket heartbeat_sink("127.0.0.1", 0);
  const std::string heartbeat_key = keygen(op.dir() / "heartbeat.key");
  // Full throttle, dead-man held, from a base station with the wrong key.
  {
    Stick stick(op.dir() / "wrong-stick");
    Station bad;
    bad.child = safety::test::spawn(station_command(op.dir() / "wrong-stick", heartbeat_sink.port(),
                                                    joystick_port, heartbeat_key, wrong_key),
                                    (op.dir() / "wrong-station.log").string());
    stick.event(EV_KEY, kDeadman, 1);
    stick.set(0, 1023, 0);
    EXPECT_TRUE(eventually([&] { return joystick()["refused"]["bad_mac"] >= 10; }, 10s))
        << joystick().dump() << "\n"
        << op.log("wrong-station.log");
    const nlohmann::json j = joystick();
    EXPECT_EQ(j["fresh"], 0) << j.dump();
    EXPECT_EQ(j["forwarded"], 0) << j.dump();
    EXPECT_EQ(op.car_state()["throttle"], 0.0) << op.car_state();
    EXPECT_LT(car.sim_status().speed_mps, 0.05) << "the wrong key never moved the car";
  }

  Stick stick(op.dir() / "stick");
  Station good;
  good.child = safety::test::spawn(
      station_command(op.dir() / "stick", heartbeat_sink.port(), joystick_port, heartbeat_key, key),
      (op.dir() / "station.log").string());
  // Not in manual mode yet: control refuses each forwarded command, counted by its reason.
  stick.set(24000, 600, 0);
  EXPECT_TRUE(eventually(
      [&] { return joystick()["control_refused"].value("not_in_this_mode", 0) >= 5; }, 10s))
      << joystick().dump() << "\n"
      << op.log("station.log");
  EXPECT_EQ(joystick()["forwarded"], 0);
  EXPECT_EQ(op.car_state()["throttle"], 0.0) << op.car_state();

  // Manual mode, stick pushed, dead-man not held: forwarded as brake 1, throttle 0.
  ASSERT_EQ(console.post("/api/control/mode", {{"mode", "manual"}}).status, 200);
  EXPECT_TRUE(eventually([&] { return joystick()["forwarded"] >= 5; }, 10s)) << joystick().dump();
  EXPECT_EQ(joystick()["last"]["deadman_held"], false);
  EXPECT_EQ(op.car_state()["throttle"], 0.0) << op.car_state();
  EXPECT_GT(op.car_state()["brake"].get<double>(), 0.9) << op.car_state();

  // Held: steering right (raw 24000: (0.732 - 0.05) / 0.95 = 0.72) and throttle
  // ((0.587 - 0.05) / 0.95 = 0.56, before control's rate limits) follow the stick.
  stick.event(EV_KEY, kDeadman, 1);
  stick.set(24000, 600, 0);
  EXPECT_TRUE(eventually(
      [&] {
        const nlohmann::json s = op.car_state();
        return s["steering"].get<double>() > 0.5 && s["throttle"].get<double>() > 0.2;
      },
      10s))
      << op.car_state() << "\n"
      << joystick().dump();
  EXPECT_TRUE(eventually([&] { return car.sim_status().speed_mps > 0.5; }, 15s))
      << "the car set off: " << car.sim_status().speed_mps;
  // Steering left, throttle released, a little brake: the car's command follows.
  stick.set(-24000, 0, 300);
  EXPECT_TRUE(eventually(
      [&] {
        const nlohmann::json s = op.car_state();
        return s["steering"].get<double>() < -0.5 && s["throttle"].get<double>() == 0.0 &&
               s["brake"].get<double>() > 0.1;
      },
      10s))
      << op.car_state();
  stick.set(0, 600, 0);
  EXPECT_TRUE(eventually([&] { return op.car_state()["throttle"].get<double>() > 0.2; }, 10s));

  // The stick's writer gone: the base station reads end of file, says so, stops sending; no
  // more forwards, and control's manual staleness brakes the car to rest.
  stick.unplug();
  EXPECT_TRUE(eventually(
      [&] { return op.log("station.log").find("joystick lost") != std::string::npos; }, 10s))
      << op.log("station.log");
  EXPECT_TRUE(eventually(
      [&] {
        const nlohmann::json s = op.car_state();
        return s["brake"].get<double>() > 0.0 && s["throttle"].get<double>() == 0.0;
      },
      5s))
      << "a stale manual command brakes: " << op.car_state();
  const std::uint64_t forwarded = joystick()["forwarded"];
  std::this_thread::sleep_for(500ms);
  EXPECT_EQ(joystick()["forwarded"], forwarded) << "nothing forwarded once the stick is gone";
  EXPECT_GT(joystick()["last_age_s"].get<double>(), 0.4) << joystick().dump();
  EXPECT_TRUE(eventually([&] { return car.sim_status().speed_mps < 0.1; }, 20s))
      << "the car comes to rest: " << car.sim_status().speed_mps << " m/s";
  (void)datagrams_waiting(heartbeat_sink);
  std::this_thread::sleep_for(300ms);
  EXPECT_GE(datagrams_waiting(heartbeat_sink), 3U) << "heartbeats go on without the joystick";
  EXPECT_EQ(car.state(), safety::State::driving) << "no trip: the joystick is not a safety input";
  const nlohmann::json j = joystick();
  EXPECT_EQ(j["refused"]["old_sequence"], 0) << j.dump();
  EXPECT_EQ(j["failed"], 0) << j.dump();
  std::printf("joystick counters: %s\n", j.dump().c_str());
}

}  // namespace
}  // namespace fsae::op::test
