// fsae-basestation as the built process with its stop button on the simulated GPIO bank,
// which it opens through the same GpioChip interface (drivers/gpio/gpio.hpp) and the same
// [drivers.gpio] path as the libgpiod backend. This test is the car: it authenticates every
// datagram the base station sends and looks at what kind each is.
#include <gtest/gtest.h>

#include <vector>

#include "safety/heartbeat_wire.hpp"
#include "tests/safety/process_rig.hpp"

namespace fsae::safety::test {
namespace {

using namespace std::chrono_literals;

struct Received {
  MessageType type;
  std::uint64_t session;
  std::uint64_t sequence;
};

// Every datagram that arrives within `how_long`; an unauthentic one fails the test.
std::vector<Received> receive_for(UdpSocket& car, const LinkKey& key,
                                  std::chrono::milliseconds how_long) {
  std::vector<Received> out;
  const auto end = std::chrono::steady_clock::now() + how_long;
  std::array<std::uint8_t, kDatagramBytes + 1> buf{};
  while (std::chrono::steady_clock::now() < end) {
    UdpPeer from;
    std::size_t len = 0;
    if (!car.try_receive(buf, from, len)) {
      std::this_thread::sleep_for(500us);
      continue;
    }
    Datagram d;
    EXPECT_EQ(decode(std::span(buf.data(), std::min(len, buf.size())), key, d), DecodeResult::ok);
    out.push_back({d.type, d.session_id, d.sequence});
  }
  return out;
}

int count(const std::vector<Received>& v, MessageType t) {
  return static_cast<int>(
      std::count_if(v.begin(), v.end(), [&](const Received& r) { return r.type == t; }));
}

TEST(SafetyBasestation, StopButtonSendsStopDatagramsAndStopsHeartbeating) {
  ProcessRig r;
  UdpSocket car{"127.0.0.1", 0};
  r.port = car.port();
  r.base =
      spawn(r.base_args({"--set", "basestation.stop_line=stop_button", "--no-ui"}), r.log, true);
  const LinkKey key = load_key_file(r.key);

  // Button released: heartbeats at 20 Hz, no STOP.
  const std::vector<Received> before = receive_for(car, key, 500ms);
  EXPECT_GE(count(before, MessageType::heartbeat), 4) << r.log_text();
  EXPECT_EQ(count(before, MessageType::stop), 0);

  (void)r.base_hw.drive(0, false);  // pressed (active-low)
  const std::vector<Received> pressed = receive_for(car, key, 600ms);
  const auto first_stop = std::find_if(pressed.begin(), pressed.end(), [](const Received& x) {
    return x.type == MessageType::stop;
  });
  ASSERT_NE(first_stop, pressed.end()) << r.log_text();
  // A heartbeat may have left in the 2 ms before the button was read; none after the STOP.
  EXPECT_LE(first_stop - pressed.begin(), 1);
  EXPECT_TRUE(std::all_of(first_stop, pressed.end(),
                          [](const Received& x) { return x.type == MessageType::stop; }));
  // STOP repeats at the heartbeat rate: 12 in 600 ms, at least half of them on a busy VM.
  EXPECT_GE(count(pressed, MessageType::stop), 6);

  // Letting go of the button does not bring the heartbeats back (only "C y" clears a STOP).
  (void)r.base_hw.drive(0, true);
  const std::vector<Received> released = receive_for(car, key, 300ms);
  EXPECT_EQ(count(released, MessageType::heartbeat), 0);
  EXPECT_GE(count(released, MessageType::stop), 2);

  // One session, and the sequence strictly increasing across heartbeats and STOPs.
  std::vector<Received> all = before;
  all.insert(all.end(), pressed.begin(), pressed.end());
  all.insert(all.end(), released.begin(), released.end());
  for (std::size_t i = 1; i < all.size(); ++i) {
    EXPECT_EQ(all[i].session, all[0].session);
    EXPECT_GT(all[i].sequence, all[i - 1].sequence);
  }
}

// The libgpiod backend is the one behind the same option: with no chip on this machine it
// must refuse to start and name the chip, never run without its stop button.
TEST(SafetyBasestation, GpiodStopButtonWithoutAChipRefusesToStart) {
  ProcessRig r;
  Child base = spawn(r.base_args({"--set", "basestation.stop_line=stop_button", "--set",
                                  "drivers.gpio.backend=gpiod", "--set",
                                  "drivers.gpio.chip=gpiochip_fsae_absent", "--no-ui"}),
                     r.log, true);
  EXPECT_EQ(base.wait_exit(), 1);
  EXPECT_NE(r.log_text().find("gpio chip 'gpiochip_fsae_absent': cannot open"), std::string::npos)
      << r.log_text();
}

}  // namespace
}  // namespace fsae::safety::test
