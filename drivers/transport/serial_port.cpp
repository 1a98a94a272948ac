#include "drivers/transport/serial_port.hpp"

#include <fcntl.h>
#include <sys/ioctl.h>
#include <termios.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <utility>

namespace fsae::drivers {
namespace {

// termios speeds by number; Linux's B-constants are not the numbers themselves.
constexpr std::array<std::pair<int, speed_t>, 24> kSpeeds{{
    {50, B50},           {75, B75},           {110, B110},         {134, B134},
    {150, B150},         {200, B200},         {300, B300},         {600, B600},
    {1200, B1200},       {2400, B2400},       {4800, B4800},       {9600, B9600},
    {19200, B19200},     {38400, B38400},     {57600, B57600},     {115200, B115200},
    {230400, B230400},   {460800, B460800},   {921600, B921600},   {1000000, B1000000},
    {1500000, B1500000}, {2000000, B2000000}, {3000000, B3000000}, {4000000, B4000000},
}};

bool to_speed(int baud, speed_t& out) {
  for (const auto& [number, speed] : kSpeeds) {
    if (number == baud) {
      out = speed;
      return true;
    }
  }
  return false;
}

std::string describe(const std::string& path) {
  std::error_code ec;
  const auto target = std::filesystem::canonical(path, ec);
  if (ec || target == path) return path;
  return path + " (" + target.string() + ")";
}

int fail(int fd, std::string& error, const std::string& path, const char* step) {
  error = "serial " + describe(path) + ": " + step + ": " + std::strerror(errno);
  if (fd >= 0) ::close(fd);
  return -1;
}

}  // namespace

bool is_supported_baud(int baud) {
  speed_t s{};
  return to_speed(baud, s);
}

int open_serial_port(const SerialSettings& settings, std::string& error) {
  speed_t speed{};
  if (!to_speed(settings.baud, speed)) {
    error = "serial " + settings.path + ": unsupported baud rate " + std::to_string(settings.baud);
    return -1;
  }
  // O_NOCTTY: a device must never become our controlling terminal (a hang-up would SIGHUP us).
  const int fd = ::open(settings.path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return fail(fd, error, settings.path, "open");
  if (settings.exclusive && ::ioctl(fd, TIOCEXCL) != 0) {
    return fail(fd, error, settings.path, "TIOCEXCL");
  }
  termios tio{};
  if (::tcgetattr(fd, &tio) != 0) return fail(fd, error, settings.path, "tcgetattr (not a tty?)");
  ::cfmakeraw(&tio);
  tio.c_cflag |= CLOCAL | CREAD;
  tio.c_cflag &= ~static_cast<tcflag_t>(CSTOPB | CRTSCTS | PARENB);
  tio.c_cc[VMIN] = 0;  // poll() does the waiting; read() returns what is there
  tio.c_cc[VTIME] = 0;
  if (::cfsetispeed(&tio, speed) != 0 || ::cfsetospeed(&tio, speed) != 0) {
    return fail(fd, error, settings.path, "cfsetspeed");
  }
  if (::tcsetattr(fd, TCSANOW, &tio) != 0) return fail(fd, error, settings.path, "tcsetattr");
  // Bytes that queued up while nobody was listening are stale; start clean.
  ::tcflush(fd, TCIFLUSH);
  return fd;
}

}  // namespace fsae::drivers
