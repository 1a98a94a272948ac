// [drivers.lowlevel] and [drivers.gpio] through the TOML loader: each range just inside and
// just outside (the bounds written again here, from lowlevel_params.cpp's sources).
#include "config/params.hpp"

#include <gtest/gtest.h>

#include <string>

#include "drivers/gpio/gpio_params.hpp"
#include "drivers/lowlevel/lowlevel_params.hpp"

namespace fsae::drivers::lowlevel {
namespace {

bool loads(const std::string& toml) {
  LowLevelParams ll;
  gpio::GpioParams gp;
  config::Loader loader;
  loader.bind(lowlevel_section(), ll);
  loader.bind(gpio::gpio_section(), gp);
  try {
    loader.load_string(toml, "test.toml");
  } catch (const config::ConfigError&) {
    return false;
  }
  return true;
}

TEST(LowLevelParams, RangesThroughTheLoader) {
  EXPECT_TRUE(loads("[drivers.lowlevel]\nack_timeout_s = 5.0\n"));
  EXPECT_FALSE(loads("[drivers.lowlevel]\nack_timeout_s = 5.001\n"));
  EXPECT_TRUE(loads("[drivers.lowlevel]\nack_timeout_s = 0.05\n"));
  EXPECT_FALSE(loads("[drivers.lowlevel]\nack_timeout_s = 0.049\n"));
  EXPECT_TRUE(loads("[drivers.lowlevel]\ncommand_period_s = 0.15\n"));
  EXPECT_FALSE(loads("[drivers.lowlevel]\ncommand_period_s = 0.151\n"));
  EXPECT_TRUE(loads("[drivers.lowlevel]\nbaud = 1000000\n"));
  EXPECT_FALSE(loads("[drivers.lowlevel]\nbaud = 1000001\n"));
  EXPECT_FALSE(loads("[drivers.lowlevel]\nprotocol = \"other\"\n"));
  EXPECT_FALSE(loads("[drivers.lowlevel]\nspeed = 1\n"));
  EXPECT_TRUE(loads("[drivers.gpio]\nbackend = \"gpiod\"\nchip = \"gpiochip2\"\n"));
  EXPECT_FALSE(loads("[drivers.gpio]\nbackend = \"sysfs\"\n"));
}

}  // namespace
}  // namespace fsae::drivers::lowlevel
