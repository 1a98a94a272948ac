#pragma once
// Names for test resources and the offsets of the default [drivers.gpio] lines.
#include <unistd.h>

#include <atomic>
#include <cstddef>
#include <string>

namespace fsae::safety::test {

inline std::string unique_name(const char* what) {
  static std::atomic<int> counter{0};
  return std::string("/fsae_test_") + what + "_" + std::to_string(::getpid()) + "_" +
         std::to_string(counter++);
}

// Offsets of the default [drivers.gpio] lines (drivers/gpio/gpio_params.cpp).
struct Lines {
  static constexpr std::size_t relay = 0, brake_release = 1, alarm = 2, alive = 7, estop = 8,
                               arm = 9, throttle = 10, power_sense = 12, brake_sense = 13;
};

}  // namespace fsae::safety::test
