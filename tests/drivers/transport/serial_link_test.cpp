// The serial transport against a pty, reached through a by-id style symlink, including the
// device vanishing (master closed, link dangling) and coming back under a new /dev/pts/N.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <stdlib.h>
#include <sys/ioctl.h>
#include <termios.h>
#include <unistd.h>

#include <array>
#include <filesystem>
#include <string>

#include "drivers/transport/serial_port.hpp"
#include "drivers/transport/stream_link.hpp"
#include "tests/drivers/fake_tty.hpp"

namespace fsae::drivers {
namespace {

constexpr std::int64_t kMs = 1'000'000;

using Pty = test::FakeTty;

class SerialLink : public ::testing::Test {
 protected:
  std::filesystem::path dir_ =
      std::filesystem::temp_directory_path() / ("fsae_serial_" + std::to_string(getpid()));
  std::filesystem::path link_ = dir_ / "usb-Test_GPS-if00";
  void SetUp() override { std::filesystem::create_directories(dir_); }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  void point_link_at(const std::string& target) {
    std::filesystem::remove(link_);
    std::filesystem::create_symlink(target, link_);
  }
  StreamLink make_link(int baud = 115200) {
    SerialSettings s{link_.string(), baud, true};
    return StreamLink(
        "gps", [s](std::string& e) { return open_serial_port(s, e); },
        BackoffParams{50 * kMs, 200 * kMs});
  }
};

std::string read_text(StreamLink& link, int timeout_ms) {
  std::array<std::uint8_t, 256> buf{};
  const ReadResult r = link.read_blocking(buf, timeout_ms);
  if (r.status != ReadStatus::data) return {};
  return std::string(reinterpret_cast<const char*>(buf.data()), r.bytes);
}

TEST_F(SerialLink, ReadsWritesAndTimesOut) {
  Pty pty;
  point_link_at(pty.tty);
  StreamLink link = make_link();
  ASSERT_TRUE(link.open_blocking()) << link.last_error();
  pty.say("$GPRMC\r\n");
  EXPECT_EQ(read_text(link, 500), "$GPRMC\r\n");
  std::array<std::uint8_t, 16> buf{};
  EXPECT_EQ(link.read_blocking(buf, 20).status, ReadStatus::timeout);
  EXPECT_EQ(link.counters().timeouts, 1U);
  const std::string cmd = "$PMTK220,200*2C\r\n";
  ASSERT_TRUE(link.write_all_blocking(
      {reinterpret_cast<const std::uint8_t*>(cmd.data()), cmd.size()}, 200));
  std::array<char, 64> got{};
  usleep(20'000);
  EXPECT_EQ(::read(pty.master, got.data(), got.size()), static_cast<ssize_t>(cmd.size()));
  EXPECT_EQ(link.counters().bytes_tx, cmd.size());
  EXPECT_EQ(link.counters().bytes_rx, 8U);
}

TEST_F(SerialLink, OpensTheTtyExclusively) {
  // Root may open an exclusive tty anyway, so ask the kernel whether the flag is set instead.
  Pty pty;
  point_link_at(pty.tty);
  std::string error;
  const int fd = open_serial_port(SerialSettings{link_.string(), 9600, true}, error);
  ASSERT_GE(fd, 0) << error;
  int exclusive = 0;
  ASSERT_EQ(::ioctl(fd, TIOCGEXCL, &exclusive), 0);
  EXPECT_EQ(exclusive, 1);
  termios t{};
  ASSERT_EQ(tcgetattr(fd, &t), 0);
  EXPECT_EQ(cfgetispeed(&t), static_cast<speed_t>(B9600));
  EXPECT_EQ(t.c_lflag & (ICANON | ECHO), 0U) << "raw mode: no line discipline, no echo";
  ::close(fd);
}

TEST_F(SerialLink, MissingDeviceAndBadBaudNameThePath) {
  std::string error;
  SerialSettings s{(dir_ / "nope").string(), 115200, true};
  EXPECT_LT(open_serial_port(s, error), 0);
  EXPECT_NE(error.find("nope"), std::string::npos) << error;
  s.baud = 12345;
  EXPECT_LT(open_serial_port(s, error), 0);
  EXPECT_NE(error.find("unsupported baud rate 12345"), std::string::npos) << error;
  EXPECT_TRUE(is_supported_baud(921600));
  EXPECT_FALSE(is_supported_baud(0));
}

TEST_F(SerialLink, DeviceThatVanishesAndReturnsIsReopenedWithBackoff) {
  auto pty = std::make_unique<Pty>();
  point_link_at(pty->tty);
  StreamLink link = make_link();
  ASSERT_TRUE(link.open_blocking());
  pty->say("a");
  EXPECT_EQ(read_text(link, 500), "a");

  pty.reset();  // unplugged: the slave reads EIO and its /dev/pts node goes away
  std::array<std::uint8_t, 16> buf{};
  ReadResult r = link.read_blocking(buf, 200);
  EXPECT_EQ(r.status, ReadStatus::closed);
  EXPECT_EQ(link.counters().disconnects, 1U);
  EXPECT_EQ(link.state(), LinkState::backoff);
  // While it is away, reads keep failing to reopen, sleeping through the back-off (no spin).
  for (int i = 0; i < 3; ++i) (void)link.read_blocking(buf, 100);
  EXPECT_GE(link.counters().open_failures, 1U);

  auto back = std::make_unique<Pty>();  // plugged in again, under a new name
  point_link_at(back->tty);
  // Bytes sent before the reopen are flushed as stale, so send once the link is open again.
  for (int i = 0; i < 20 && link.state() != LinkState::open; ++i) (void)link.read_blocking(buf, 50);
  ASSERT_EQ(link.state(), LinkState::open) << link.last_error();
  back->say("b");
  const std::string got = read_text(link, 500);
  EXPECT_EQ(got, "b");
  EXPECT_EQ(link.counters().reconnects, 1U);
  EXPECT_EQ(link.state(), LinkState::open);
}

}  // namespace
}  // namespace fsae::drivers
