#pragma once
// The joystick tests' helpers (joystick_test.cpp on the whole car, joystick_api_test.cpp on
// fsae-sim + fsae-control): a FIFO as fsae-basestation's joystick, the base station itself,
// key files. Test side: blocking, bounded waits scaled with sanitized builds.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <linux/input.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "tests/operator/operator_rig.hpp"

namespace fsae::op::test {

// The base station's fallback ranges (a FIFO answers no EVIOCGABS): steering -32768..32767,
// pedals 0..1023, deadband 0.05, dead-man BTN_TR.
inline constexpr int kDeadman = BTN_TR;

// A joystick for fsae-basestation: a FIFO this test writes evdev records into.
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
  // The writer gone: the base station reads end of file (a real device: ENODEV).
  void unplug() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }
  // A writer again: the base station's next reopen finds it.
  void replug() {
    if (fd_ < 0) fd_ = ::open(path_.c_str(), O_RDWR | O_CLOEXEC);
  }

 private:
  fs::path path_;
  int fd_ = -1;
};

// A second fsae-basestation, killed and reaped with its scope.
struct Station {
  safety::test::Child child;
  ~Station() { child.kill_and_reap(); }
};

// A new key file by `fsae-basestation keygen`.
inline std::string keygen(const fs::path& path) {
  const std::string cmd =
      std::string(FSAE_BIN_DIR) + "/fsae-basestation keygen " + path.string() + " >/dev/null";
  if (std::system(cmd.c_str()) != 0) throw std::runtime_error("keygen " + path.string());
  return path.string();
}

// Its heartbeats to sink_port (a socket of the test, not a watchdog), its joystick the FIFO,
// its drive datagrams to fsae-operator's joystick_port.
inline std::vector<std::string> station_command(const fs::path& fifo, int sink_port,
                                                int joystick_port, const std::string& heartbeat_key,
                                                const std::string& joystick_key) {
  std::vector<std::string> args = {std::string(FSAE_BIN_DIR) + "/fsae-basestation"};
  for (const std::string& s : std::vector<std::string>{
           "basestation.car_address=127.0.0.1", "basestation.car_port=" + std::to_string(sink_port),
           "basestation.bind_address=127.0.0.1", "basestation.key_file=" + heartbeat_key,
           "basestation.joystick_device=" + fifo.string(),
           "basestation.operator_address=127.0.0.1:" + std::to_string(joystick_port),
           "basestation.joystick_key_file=" + joystick_key, "basestation.joystick_reopen_s=0.2",
           "basestation.joystick_deadman_button=" + std::to_string(kDeadman)}) {
    args.push_back("--set");
    args.push_back(s);
  }
  return args;
}

// Polls at 20 Hz: these predicates ask over HTTP or shared memory.
template <class Pred>
inline bool eventually(Pred pred, std::chrono::milliseconds limit) {
  using namespace std::chrono_literals;
  return safety::test::wait_until(
      [&] {
        if (pred()) return true;
        std::this_thread::sleep_for(50ms);
        return false;
      },
      limit * kSlow);
}

}  // namespace fsae::op::test
