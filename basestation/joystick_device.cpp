#include "basestation/joystick_device.hpp"

#include <fcntl.h>
#include <linux/input.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>

namespace fsae::basestation {

JoystickDevice::JoystickDevice(std::string path, const JoystickConfig& configured,
                               std::int64_t reopen_ns)
    : path_(std::move(path)),
      configured_(configured),
      config_(configured),
      reopen_ns_(reopen_ns),
      state_(resting_state(configured)) {}

JoystickDevice::~JoystickDevice() {
  if (fd_ >= 0) ::close(fd_);
}

void JoystickDevice::read_ranges() noexcept {
  config_ = configured_;
  for (AxisConfig* a : {&config_.steering, &config_.throttle, &config_.brake}) {
    input_absinfo info{};
    // ENOTTY on a FIFO or a file, EINVAL for an axis the device lacks: keep the configured
    // range. A device's own degenerate range is no better than ours either.
    if (::ioctl(fd_, EVIOCGABS(static_cast<unsigned>(a->code)), &info) == 0 &&
        info.minimum < info.maximum) {
      a->min_raw = info.minimum;
      a->max_raw = info.maximum;
    }
  }
}

void JoystickDevice::try_open(std::int64_t now_ns) noexcept {
  if (now_ns < next_open_ns_) return;
  next_open_ns_ = now_ns + reopen_ns_;
  fd_ = ::open(path_.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd_ < 0) {
    ++open_failures_;
    last_error_ = std::string("open: ") + std::strerror(errno);
    return;
  }
  ++opens_;
  last_error_.clear();
  read_ranges();
  state_ = resting_state(config_);
  parser_.reset();
  resync();
}

// The device's current axis values and dead-man, where it tells them (a FIFO does not): at
// open, so a stick held over when it comes back is read as held; after SYN_DROPPED, so a
// release the kernel dropped is not missed. Unknown, the dead-man reads released (brake).
void JoystickDevice::resync() noexcept {
  for (const auto& [axis, raw] : {std::pair{&config_.steering, &state_.steering_raw},
                                  std::pair{&config_.throttle, &state_.throttle_raw},
                                  std::pair{&config_.brake, &state_.brake_raw}}) {
    input_absinfo info{};
    if (::ioctl(fd_, EVIOCGABS(static_cast<unsigned>(axis->code)), &info) == 0) {
      *raw = info.value;
    }
  }
  std::array<std::uint8_t, KEY_MAX / 8 + 1> keys{};
  const auto button = static_cast<std::size_t>(config_.deadman_button);
  state_.deadman_down = config_.deadman_button != 0 &&
                        ::ioctl(fd_, EVIOCGKEY(keys.size()), keys.data()) >= 0 &&
                        (keys[button / 8] & (1U << (button % 8))) != 0;
}

void JoystickDevice::lose(const char* what, int err, std::int64_t now_ns) noexcept {
  ::close(fd_);
  fd_ = -1;
  ++losses_;
  last_error_ = std::string(what) + (err != 0 ? std::string(": ") + std::strerror(err) : "");
  state_ = resting_state(config_);
  next_open_ns_ = now_ns + reopen_ns_;
}

void JoystickDevice::poll(std::int64_t now_ns) noexcept {
  if (fd_ < 0) try_open(now_ns);
  if (fd_ < 0) return;
  std::array<std::uint8_t, 64 * EventParser::kRecordBytes> buf{};
  // Bounded, so a device flooding events cannot hold the base station's loop.
  for (int reads = 0; reads < 16; ++reads) {
    const ssize_t n = ::read(fd_, buf.data(), buf.size());
    if (n > 0) {
      const std::uint64_t dropped = state_.syn_dropped;
      parser_.feed(std::span(buf.data(), static_cast<std::size_t>(n)),
                   [&](const InputEvent& e) { (void)apply(state_, e, config_); });
      if (state_.syn_dropped != dropped) resync();
      continue;
    }
    if (n == 0) return lose("end of file", 0, now_ns);
    if (errno == EAGAIN || errno == EINTR) return;
    return lose("read", errno, now_ns);
  }
}

std::string JoystickDevice::status() const {
  if (fd_ >= 0) return "joystick ok";
  if (opens_ == 0) return "joystick not open (" + last_error_ + "), retrying";
  return "joystick lost (" + last_error_ + "), retrying";
}

}  // namespace fsae::basestation
