// The libgpiod backend without hardware: this machine has no GPIO chip and no gpio-sim
// module, so only the failure to open a chip that does not exist is checked.
#include "drivers/gpio/gpio_gpiod.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "drivers/gpio/gpio_params.hpp"

namespace fsae::drivers::gpio {
namespace {

using ::testing::HasSubstr;

TEST(GpioGpiod, MissingChipFailsNamingIt) {
  try {
    GpiodChip chip("gpiochip_fsae_missing");
    FAIL() << "opened a chip that does not exist";
  } catch (const GpioError& e) {
    EXPECT_THAT(e.what(), HasSubstr("gpio chip 'gpiochip_fsae_missing': cannot open"));
  }
}

TEST(GpioGpiod, OpenChipUsesTheGpiodBackend) {
  GpioParams p = gpio_section().defaults();
  p.backend = "gpiod";
  p.chip = "/dev/gpiochip_fsae_missing";
  EXPECT_THROW((void)open_chip(p), GpioError);
}

}  // namespace
}  // namespace fsae::drivers::gpio
