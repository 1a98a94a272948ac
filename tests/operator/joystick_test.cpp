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
#include <fcntl.h>
#include <gtest/gtest.h>
#include <linux/input.h>
#include <sys/stat.h>
#include <unistd.h>

#include <thread>

#include "tests/operator/whole_car.hpp"

namespace fsae::op::test {
namespace {

using namespace std::chrono_literals;
using safety::test::wait_until;

// The base station's fallback ranges (a FIFO answers no EVIOCGABS): steering -32768..32767,
// pedals 0..1023, deadband 0.05, dead-man BTN_TR.
constexpr int kDeadman = BTN_TR;

class Stick {
 public:
  // O_RDWR: the FIFO always has a writer while this is open (the base station reads no end of
  // file), and opening does not wait for the reader.
  explicit Stick(const fs::path& path) : path_(path) {
    if (::mkfifo(path.c_str(), 0600) != 0) throw std::runtime_error("mkfifo " + path.string());
    fd_ = ::open(path.c_str(), O_RDWR | O_CLOEXEC);
  }
  ~Stick() { unplug(); }
  void event(std::uint16_t type, std::uint16_t code, std::int32_t value) const {
    input_event e{};
    e.type = type;
    e.code = code;
    e.value = value;
    ASSERT_EQ(::write(fd_, &e, sizeof e), static_cast<ssize_t>(sizeof e));
  }
  void set(std::int32_t steer_raw, std::int32_t throttle_raw, std::int32_t brake_raw) const {
    event(EV_ABS, ABS_X, steer_raw);
    event(EV_ABS, ABS_RZ, throttle_raw);
    event(EV_ABS, ABS_Z, brake_raw);
    event(EV_SYN, SYN_REPORT, 0);
  }
  void unplug() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }
  [[nodiscard]] bool open() const { return fd_ >= 0; }

 private:
  fs::path path_;
  int fd_ = -1;
};

struct Station {
  safety::test::Child child;
  ~Station() { child.kill_and_reap(); }
};

std::string keygen(const fs::path& path) {
  const std::string cmd =
      std::string(FSAE_BIN_DIR) + "/fsae-basestation keygen " + path.string() + " >/dev/null";
  if (std::system(cmd.c_str()) != 0) throw std::runtime_error("keygen " + path.string());
  return path.string();
}

std::vector<std::string> station_command(const fs::path& fifo, int sink_port, int joystick_port,
                                         const std::string& heartbeat_key,
                                         const std::string& joystick_key) {
  std::vector<std::string> args = {std::string(FSAE_BIN_DIR) + "/fsae-basestation"};
  for (const std::string& s : std::vector<std::string>{
           "basestation.car_address=127.0.0.1", "basestation.car_port=" + std::to_string(sink_port),
        "basestation.bind_address=127.0.0.1", "basestation.key_file=" + heartbeat_key,
        "basestation.joystick_device=" + fifo.string(),
        "basestation.operator_address=127.0.0.1:" + std::to_string(joystick_port),
        "basestation.joystick_key_file=" + joystick_key,
        "basestation.joystick_reopen_s=0.2",
        "basestation.joystick_deadman_button=" + std::to_string(kDeadman)}) {
    args.push_back("--set");
    args.push_back(s);
  }
  return args;
}

// Polls at 20 Hz: these predicates ask over HTTP or shared memory.
template <class Pred>
bool eventually(Pred pred, std::chrono::milliseconds limit) {
  return wait_until(
      [&] {
        if (pred()) return true;
        std::this_thread::sleep_for(50ms);
        return false;
      },
      limit * kSlow);
}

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
  ASSERT_TRUE(eventually([&] { return op.car_state()["estimate_stale"] == false; }, 30s));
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
    bad.child = safety::test::spawn(station_command(op.dir() / "wrong-stick",
                                                    heartbeat_sink.port(), joystick_port,
                                                    heartbeat_key, wrong_key),
                                    (op.dir() / "wrong-station.log").string());
    stick.event(EV_KEY, kDeadman, 1);
    stick.set(0, 1023, 0);
    EXPECT_TRUE(eventually([&] { return joystick()["refused"]["bad_mac"] >= 10; }, 10s))
        << joystick().dump() << "\n" << op.log("wrong-station.log");
    const nlohmann::json j = joystick();
    EXPECT_EQ(j["fresh"], 0) << j.dump();
    EXPECT_EQ(j["forwarded"], 0) << j.dump();
    EXPECT_EQ(op.car_state()["throttle"], 0.0) << op.car_state();
    EXPECT_LT(car.sim_status().speed_mps, 0.05) << "the wrong key never moved the car";
  }

  Stick stick(op.dir() / "stick");
  Station good;
  good.child = safety::test::spawn(station_command(op.dir() / "stick", heartbeat_sink.port(),
                                                   joystick_port, heartbeat_key, key),
                                   (op.dir() / "station.log").string());
  // Not in manual mode yet: control refuses each forwarded command, counted by its reason.
  stick.set(24000, 600, 0);
  EXPECT_TRUE(eventually(
      [&] { return joystick()["control_refused"].value("not_in_this_mode", 0) >= 5; }, 10s))
      << joystick().dump() << "\n" << op.log("station.log");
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
      << op.car_state() << "\n" << joystick().dump();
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
