#pragma once
// The joystick's I/O half: opens basestation.joystick_device (evdev), reads the axis ranges
// with EVIOCGABS when the device answers it (a FIFO does not: the configured ranges stay), and
// reads records without blocking. A driver state machine (style.md §8): closed -> open ->
// streaming; a read that ends (EOF) or fails (ENODEV: unplugged) closes it, counted, and it is
// opened again every reopen period. Called from fsae-basestation's poll loop; never blocks.

#include <cstdint>
#include <string>

#include "basestation/joystick_input.hpp"

namespace fsae::basestation {

class JoystickDevice {
 public:
  JoystickDevice(std::string path, const JoystickConfig& configured, std::int64_t reopen_ns);
  ~JoystickDevice();
  JoystickDevice(const JoystickDevice&) = delete;
  JoystickDevice& operator=(const JoystickDevice&) = delete;

  // Opens when due, then reads everything waiting. One open(2) or a few read(2)s.
  void poll(std::int64_t now_ns) noexcept;

  [[nodiscard]] bool is_open() const noexcept { return fd_ >= 0; }
  [[nodiscard]] StickOutput output() const noexcept { return basestation::output(state_, config_); }
  // "joystick ok", "joystick lost (read: No such device), retrying": for the status line.
  [[nodiscard]] std::string status() const;
  [[nodiscard]] std::uint64_t opens() const noexcept { return opens_; }
  [[nodiscard]] std::uint64_t losses() const noexcept { return losses_; }
  [[nodiscard]] std::uint64_t open_failures() const noexcept { return open_failures_; }
  [[nodiscard]] const JoystickConfig& config() const noexcept { return config_; }

 private:
  void try_open(std::int64_t now_ns) noexcept;
  void lose(const char* what, int err, std::int64_t now_ns) noexcept;
  void read_ranges() noexcept;
  void resync() noexcept;

  std::string path_;
  JoystickConfig configured_, config_;
  std::int64_t reopen_ns_;
  int fd_ = -1;
  std::int64_t next_open_ns_ = 0;
  JoystickState state_;
  EventParser parser_;
  std::string last_error_;
  std::uint64_t opens_ = 0, losses_ = 0, open_failures_ = 0;
};

}  // namespace fsae::basestation
