#pragma once
// Watches the supervisor's brake line on the car's simulated GPIO bank from a thread of its
// own, every 50 us (the fault-injection bench's resolution), so STOP -> brake is measured at
// the wire the brake hangs on, not from truth.csv's 10 ms rows. The line is `brake_release`
// (fail-safe: the brake is applied unless a live supervisor holds the line active) or, in
// builds before the fail-safe brake, `brake_interlock` (active = apply).

#include <atomic>
#include <cstdint>
#include <optional>
#include <string>
#include <thread>

#include "drivers/gpio/gpio_sim.hpp"

namespace fsae::mission {

class BrakeWatch {
 public:
  // Attaches to the bank (waits up to 5 s for fsae-sim to create it); throws naming the bank
  // when it has neither brake line.
  explicit BrakeWatch(const std::string& gpio_shm);
  ~BrakeWatch();
  BrakeWatch(const BrakeWatch&) = delete;
  BrakeWatch& operator=(const BrakeWatch&) = delete;

  [[nodiscard]] bool applied() const { return applied_since_ns_.load() != 0; }
  // CLOCK_MONOTONIC of the first look that found the brake applied, if it is applied now.
  [[nodiscard]] std::optional<std::int64_t> applied_since_ns() const;
  [[nodiscard]] const std::string& line_name() const { return line_name_; }

 private:
  void run();
  [[nodiscard]] bool read_applied() const;

  drivers::gpio::SimHardware bank_;
  std::size_t offset_ = 0;
  bool fail_safe_ = true;  // brake_release: applied unless held active
  std::string line_name_;
  std::atomic<std::int64_t> applied_since_ns_{0};
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace fsae::mission
