#include "sim/app/pty_device.hpp"

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

namespace fsae::sim::app {

PtyDevice::PtyDevice(std::string name) : name_(std::move(name)) {
  // Close-on-exec: a process started later must not hold the device open, or its hang-up
  // (how an open of the port is seen: the Arduino's reset) never comes.
  fd_ = posix_openpt(O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd_ < 0) throw std::runtime_error(name_ + ": posix_openpt: " + std::strerror(errno));
  char path[128];
  if (grantpt(fd_) != 0 || unlockpt(fd_) != 0 || ptsname_r(fd_, path, sizeof path) != 0) {
    const std::string err = std::strerror(errno);
    ::close(fd_);
    throw std::runtime_error(name_ + ": cannot set up the pty: " + err);
  }
  slave_path_ = path;
  // Raw both ways: the Xsens stream is binary, and NMEA must not have CR LF rewritten.
  termios t{};
  if (tcgetattr(fd_, &t) == 0) {
    cfmakeraw(&t);
    tcsetattr(fd_, TCSANOW, &t);
  }
}

PtyDevice::~PtyDevice() {
  if (fd_ >= 0) ::close(fd_);
}

bool PtyDevice::poll_opened() {
  pollfd p{fd_, POLLIN, 0};
  ::poll(&p, 1, 0);
  const bool now_open = (p.revents & POLLHUP) == 0;
  const bool opened = now_open && !open_;
  open_ = now_open;
  return opened;
}

std::size_t PtyDevice::read_some(std::span<std::uint8_t> buf) {
  if (!open_) return 0;
  const ssize_t n = ::read(fd_, buf.data(), buf.size());
  return n > 0 ? static_cast<std::size_t>(n) : 0;
}

void PtyDevice::write(const std::string& bytes) {
  if (bytes.empty()) return;
  if (!open_) {
    dropped_ += bytes.size();
    return;
  }
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
    if (n <= 0) break;
    done += static_cast<std::size_t>(n);
  }
  dropped_ += bytes.size() - done;
}

}  // namespace fsae::sim::app
