// DeviceReader and LowLevelWriter on a real pty, with the test playing the Arduino.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <stdlib.h>
#include <termios.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <variant>

#include "drivers/capture/capture_format.hpp"
#include "drivers/lowlevel/lowlevel_parser.hpp"
#include "drivers/reader/device_reader.hpp"
#include "drivers/reader/lowlevel_writer.hpp"
#include "drivers/reader/reader_params.hpp"
#include "drivers/reader/reader_thread.hpp"
#include "drivers/reader/wake_signal.hpp"
#include "drivers/transport/serial_port.hpp"
#include "rt/clock.hpp"
#include "tests/drivers/fake_tty.hpp"

namespace fsae::drivers {
namespace {

using LowLevelItem =
    std::variant<lowlevel::Ack, lowlevel::ErrorReport, lowlevel::Booted, lowlevel::Status>;
constexpr std::int64_t kMs = 1'000'000;

struct Arduino : test::FakeTty {  // the far end of a pty
  std::string heard(int wait_ms = 50) const {
    usleep(static_cast<useconds_t>(wait_ms) * 1000);
    char buf[256];
    const int flags = fcntl(master, F_GETFL);
    fcntl(master, F_SETFL, flags | O_NONBLOCK);
    std::string all;  // everything waiting, however much
    for (ssize_t n; (n = ::read(master, buf, sizeof buf)) > 0;) {
      all.append(buf, static_cast<std::size_t>(n));
    }
    fcntl(master, F_SETFL, flags);
    return all;
  }
};

StreamLink serial_link(const std::string& tty) {
  return test::serial_link("lowlevel", tty, 115200);
}

TEST(ReaderLowLevel, StampsAndRoutesMessagesAndCountsRingDrops) {
  Arduino arduino;
  StreamLink link = serial_link(arduino.tty);
  ASSERT_TRUE(link.open_blocking()) << link.last_error();
  lowlevel::Parser parser;
  ipc::SpscRing<LowLevelItem, 2> ring;  // room for two: the third message is dropped
  auto router = [&](std::int64_t t, const auto& m) { return stamp_and_push(ring, t, m); };
  DeviceReader reader(link, parser, router, 100);

  const std::int64_t before = rt::monotonic_now_ns();
  arduino.say("ACKS-45\r\nER5\r\nFinished booting\r\n");
  for (int i = 0; i < 10 && parser.counters().frames < 3; ++i) reader.step_blocking();

  LowLevelItem item;
  ASSERT_TRUE(ring.try_pop(item));
  ASSERT_TRUE(std::holds_alternative<lowlevel::Ack>(item));
  EXPECT_EQ(std::get<lowlevel::Ack>(item).value, -45);
  EXPECT_GE(std::get<lowlevel::Ack>(item).rx_time_ns, before);
  ASSERT_TRUE(ring.try_pop(item));
  ASSERT_TRUE(std::holds_alternative<lowlevel::ErrorReport>(item));
  EXPECT_EQ(std::get<lowlevel::ErrorReport>(item).code, lowlevel::ErrorCode::command_timeout);
  EXPECT_FALSE(ring.try_pop(item)) << "the boot line did not fit and was dropped";

  ReaderStatus status;
  ASSERT_TRUE(reader.status_cell().try_load(status));
  EXPECT_EQ(status.link.ring_drops, 1U);
  EXPECT_EQ(status.parser.frames, 3U);
  EXPECT_EQ(status.state, LinkState::open);
  EXPECT_GE(status.last_rx_ns, before);
}

TEST(ReaderLowLevel, TeesEveryByteToACapture) {
  const auto path =
      std::filesystem::temp_directory_path() / ("fsae_reader_" + std::to_string(getpid()) + ".cap");
  Arduino arduino;
  StreamLink link = serial_link(arduino.tty);
  ASSERT_TRUE(link.open_blocking());
  lowlevel::Parser parser;
  ipc::SpscRing<LowLevelItem, 16> ring;
  {
    CaptureWriter tee(path, "lowlevel");
    auto router = [&](std::int64_t t, const auto& m) { return stamp_and_push(ring, t, m); };
    DeviceReader reader(link, parser, router, 100, &tee);
    arduino.say("ACKA50\n");
    for (int i = 0; i < 10 && parser.counters().frames < 1; ++i) reader.step_blocking();
  }
  std::string bytes;
  const CaptureSummary s = read_capture(path, [&](std::int64_t, std::span<const std::uint8_t> b) {
    bytes.append(b.begin(), b.end());
  });
  EXPECT_EQ(s.device_name, "lowlevel");
  EXPECT_EQ(bytes, "ACKA50\n");
  std::filesystem::remove(path);
}

msg::ActuatorCommand command(std::int64_t issued_ns, int steer, int throttle, int brake) {
  msg::ActuatorCommand c{};
  c.version = msg::ActuatorCommand::kVersion;
  c.issued_ns = issued_ns;
  c.release_ns = issued_ns;
  c.steer_cmd = static_cast<std::int16_t>(steer);
  c.throttle_cmd = static_cast<std::uint8_t>(throttle);
  c.brake_cmd = static_cast<std::uint8_t>(brake);
  return c;
}

TEST(ReaderLowLevelWriter, SendsNewCommandsAtOnceRepeatsWhileFreshNeverAnInvalidOne) {
  Arduino arduino;
  StreamLink link = serial_link(arduino.tty);
  ASSERT_TRUE(link.open_blocking());
  ipc::SpscRing<msg::ActuatorCommand, 8> commands;
  WakeSignal wake;
  constexpr std::int64_t kStale = 200 * kMs;  // written here independently of any config
  constexpr std::int64_t kResend = 50 * kMs;
  LowLevelWriter<8> writer(commands, link, wake, {kStale, kResend}, 100);

  EXPECT_EQ(writer.step_blocking(1000 * kMs), "") << "nothing sent before the first command";
  ASSERT_TRUE(commands.try_push(command(1000 * kMs, -10, 50, 0)));
  ASSERT_TRUE(commands.try_push(command(1010 * kMs, -12, 60, 0)));  // the newest wins
  EXPECT_EQ(writer.step_blocking(1011 * kMs), "S-12\nB0\nA60\n");
  EXPECT_EQ(arduino.heard(), "S-12\nB0\nA60\n");
  EXPECT_EQ(writer.step_blocking(1012 * kMs), "") << "no repeat before the resend period";
  // Repeated while fresh, up to the stale limit exactly...
  EXPECT_EQ(writer.step_blocking(1010 * kMs + kStale), "S-12\nB0\nA60\n");
  // ...and not one nanosecond after: the firmware's own timeout must then brake the car.
  EXPECT_EQ(writer.step_blocking(1010 * kMs + kStale + 1), "");
  EXPECT_EQ(writer.counters().stale_cycles, 2U);

  ASSERT_TRUE(commands.try_push(command(2000 * kMs, 500, 0, 0)));  // steer out of range (int16)
  EXPECT_EQ(writer.step_blocking(2001 * kMs), "");
  EXPECT_EQ(writer.counters().rejected, 1U);
  EXPECT_EQ(writer.step_blocking(2100 * kMs), "") << "a refused command is not retried";
  EXPECT_EQ(writer.counters().frames_sent, 2U);
  EXPECT_EQ(writer.latency().release_to_write.count(), 1U) << "a repeat is not a new latency";
}

TEST(ReaderLowLevelWriter, WriterThreadWakesOnEachCommandAndFallsSilentWhenTheLoopStops) {
  Arduino arduino;
  StreamLink link = serial_link(arduino.tty);
  ASSERT_TRUE(link.open_blocking());
  ipc::SpscRing<msg::ActuatorCommand, 8> commands;
  WakeSignal wake;
  // A resend period far longer than the loop's: every frame heard is a woken send.
  LowLevelWriter<8> writer(commands, link, wake, {100 * kMs, 10'000 * kMs}, 100);
  {
    ReaderThread thread(
        "lowlevel-writer",
        reader_thread_config(reader_section().defaults(), ReaderDevice::lowlevel, false),
        256 * 1024, [] { return std::string(); },
        [&](const std::atomic<bool>& stop) { writer.run_blocking(stop); });
    ASSERT_EQ(thread.wait_started_blocking(5000), std::optional<std::string>(""));
    // The loop (this thread) issues a command every 10 ms for 0.3 s, then dies.
    for (int i = 0; i < 30; ++i) {
      (void)commands.try_push(command(rt::monotonic_now_ns(), -5, 40 + i, 0));
      wake.notify_rt();
      usleep(10'000);
    }
    std::string heard = arduino.heard(150);
    EXPECT_NE(heard.find("S-5\nB0\nA69\n"), std::string::npos) << "the last command: " << heard;
    EXPECT_EQ(arduino.heard(300), "") << "a stale command must not be replayed";
  }
  // Woken sends, not a period: with a 10 s resend period only wake-ups can explain these.
  EXPECT_GE(writer.counters().frames_sent, 20U);
  EXPECT_EQ(writer.counters().write_failures, 0U);
  EXPECT_EQ(writer.latency().release_to_write.count(), writer.counters().frames_sent);
}

}  // namespace
}  // namespace fsae::drivers
