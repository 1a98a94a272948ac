#pragma once
// The far end of a pty, standing in for a serial device (GPS, IMU, Arduino) in driver tests:
// the code under test opens `tty`; the test reads and writes `master`.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <stdlib.h>
#include <termios.h>
#include <unistd.h>

#include <string>

#include "drivers/transport/serial_port.hpp"
#include "drivers/transport/stream_link.hpp"

namespace fsae::drivers::test {

struct FakeTty {
  int master = -1;
  std::string tty;

  FakeTty() {
    master = posix_openpt(O_RDWR | O_NOCTTY);
    grantpt(master);
    unlockpt(master);
    tty = ptsname(master);
    // Raw: the master must not echo what the link writes back into what the link reads.
    termios t{};
    tcgetattr(master, &t);
    cfmakeraw(&t);
    tcsetattr(master, TCSANOW, &t);
  }
  FakeTty(const FakeTty&) = delete;
  FakeTty& operator=(const FakeTty&) = delete;
  ~FakeTty() { close_master(); }

  // Unplugs the device: the tty side then reads EIO and its /dev/pts node goes away.
  void close_master() {
    if (master >= 0) ::close(master);
    master = -1;
  }

  void say(const std::string& s) const {
    ASSERT_EQ(::write(master, s.data(), s.size()), static_cast<ssize_t>(s.size()));
  }
};

// A link to `tty` as the readers open their devices, with a short back-off for tests.
inline StreamLink serial_link(const std::string& name, const std::string& tty, int baud) {
  constexpr std::int64_t kMs = 1'000'000;
  const SerialSettings s{tty, baud, true};
  return StreamLink(
      name, [s](std::string& e) { return open_serial_port(s, e); },
      BackoffParams{50 * kMs, 200 * kMs});
}

}  // namespace fsae::drivers::test
