#pragma once
// The USB cable between fsae-control and the simulated Arduino, made cuttable: the mission
// opens fsae-sim's low-level pty as the car's USB host would, and offers fsae-control a pty
// of its own behind a symlink (the path in the devices.json fsae-control is given); a thread
// copies bytes both ways as they arrive. cut() is the cable pulled: both ends close, so
// fsae-control's reads fail (EIO) and the Arduino hears nothing (its 500 ms command timeout
// brakes). restore() plugs it back: a new pty behind the same symlink, and reopening fsae-sim's
// pty resets the Arduino as a USB reconnect does.

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "sim/app/pty_device.hpp"

namespace fsae::mission {

class LowLevelLink {
 public:
  // Throws std::runtime_error naming the tty or the link path it could not open.
  LowLevelLink(std::string sim_tty, std::string link_path);
  ~LowLevelLink();
  LowLevelLink(const LowLevelLink&) = delete;
  LowLevelLink& operator=(const LowLevelLink&) = delete;

  [[nodiscard]] const std::string& path() const { return link_path_; }
  void cut();
  void restore();
  [[nodiscard]] std::uint64_t bytes_to_arduino() const { return to_arduino_.load(); }
  [[nodiscard]] std::uint64_t arduino_resets() const { return resets_.load(); }

 private:
  void plug();
  [[nodiscard]] bool open_sim_tty();  // with mutex_ held; false: errno says why
  void run();

  std::string sim_tty_, link_path_;
  std::mutex mutex_;  // guards the two ends against cut()/restore() from the mission's thread
  int sim_fd_ = -1;
  std::unique_ptr<sim::app::PtyDevice> pty_;
  std::atomic<std::uint64_t> to_arduino_{0};
  std::atomic<std::uint64_t> resets_{0};
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace fsae::mission
