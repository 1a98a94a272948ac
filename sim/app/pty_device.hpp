#pragma once
// One emulated serial device on a pseudo-terminal: we hold the master, a client opens the
// slave path (as it would /dev/ttyUSB0). Raw mode, non-blocking. Output while no client has
// the slave open is dropped, as a real device's is when nobody listens.

#include <cstdint>
#include <span>
#include <string>

namespace fsae::sim::app {

class PtyDevice {
 public:
  // Start-up: throws std::runtime_error naming the device.
  explicit PtyDevice(std::string name);
  ~PtyDevice();
  PtyDevice(const PtyDevice&) = delete;
  PtyDevice& operator=(const PtyDevice&) = delete;

  [[nodiscard]] const std::string& slave_path() const { return slave_path_; }
  // Polls the hang-up state; returns true once per transition from closed to open.
  bool poll_opened();
  [[nodiscard]] bool client_open() const { return open_; }
  // Non-blocking read into buf; returns bytes read (0 if none).
  std::size_t read_some(std::span<std::uint8_t> buf);
  // Writes what fits; the rest is counted as dropped (a full tty buffer loses data).
  void write(const std::string& bytes);
  [[nodiscard]] std::uint64_t dropped_bytes() const { return dropped_; }

 private:
  std::string name_;
  int fd_ = -1;
  std::string slave_path_;
  bool open_ = false;
  std::uint64_t dropped_ = 0;
};

}  // namespace fsae::sim::app
