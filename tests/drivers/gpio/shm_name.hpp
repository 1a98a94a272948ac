#pragma once
// A shared-memory name unique to this process and test, unlinked at the end of the test.
#include <unistd.h>

#include <atomic>
#include <string>

#include "drivers/gpio/gpio_sim.hpp"

namespace fsae::drivers::gpio::test {

struct ShmName {
  std::string name;
  ShmName() {
    static std::atomic<int> counter{0};
    name = "/fsae_gpio_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++);
  }
  ~ShmName() { SimHardware::remove(name); }
};

}  // namespace fsae::drivers::gpio::test
