// The [drivers.gpio] line list: the defaults, and one clear error per kind of mistake.
#include "drivers/gpio/gpio_params.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace fsae::drivers::gpio {
namespace {

using ::testing::HasSubstr;

std::string error_of(std::string_view text) {
  try {
    (void)parse_line_specs(text);
  } catch (const GpioError& e) {
    return e.what();
  }
  return "no error";
}

TEST(GpioParams, DefaultsDescribeTheSafetyLines) {
  const GpioParams p = gpio_section().defaults();
  EXPECT_EQ(p.backend, "sim");
  EXPECT_EQ(gpio_section().table(), "drivers.gpio");
  const auto specs = parse_line_specs(p.lines);
  ASSERT_EQ(specs.size(), 14U);
  EXPECT_EQ(specs[0].name, "trip_relay");
  EXPECT_EQ(specs[0].direction, Direction::output);
  EXPECT_EQ(specs[1].name, "brake_release");  // active high: a dead or cut line brakes
  EXPECT_FALSE(specs[1].active_low);
  EXPECT_EQ(specs[8].name, "dash_estop");
  EXPECT_EQ(specs[8].direction, Direction::input);
  EXPECT_TRUE(specs[8].active_low);
  const auto names = sim_line_names(specs);
  ASSERT_EQ(names.size(), 14U);
  EXPECT_EQ(names[7], "alive");
}

TEST(GpioParams, ChipLineNamesAndOffsets) {
  const auto specs = parse_line_specs("a=out:17,b=in:ESTOP_IN:active_low,c=in:0");
  ASSERT_EQ(specs.size(), 3U);
  EXPECT_EQ(specs[0].offset, 17);
  EXPECT_TRUE(specs[0].chip_line_name.empty());
  EXPECT_EQ(specs[1].offset, -1);
  EXPECT_EQ(specs[1].chip_line_name, "ESTOP_IN");
  EXPECT_TRUE(specs[1].active_low);
  const LineRequest r = to_request(specs[1], "fsae-watchdog");
  EXPECT_EQ(r.line_name, "ESTOP_IN");
  EXPECT_EQ(r.consumer, "fsae-watchdog");
  const auto names = sim_line_names(specs);
  ASSERT_EQ(names.size(), 18U);
  EXPECT_EQ(names[0], "c");
  EXPECT_EQ(names[1], "ESTOP_IN");  // first free offset
  EXPECT_EQ(names[2], "line2");
  EXPECT_EQ(names[17], "a");
  EXPECT_TRUE(parse_line_specs("").empty());
}

TEST(GpioParams, EveryMistakeIsNamed) {
  EXPECT_THAT(error_of("alarm=up:2"),
              HasSubstr("entry 1 ('alarm=up:2'): direction must be 'in' or 'out'"));
  EXPECT_THAT(error_of("a=out:1,Bad=in:2"), HasSubstr("entry 2 ('Bad=in:2'): name must be"));
  EXPECT_THAT(error_of("a=out:1,a=in:2"), HasSubstr("line name 'a' given twice"));
  EXPECT_THAT(error_of("a=out:1,b=in:1"), HasSubstr("offset 1 already used by 'a'"));
  EXPECT_THAT(error_of("a=out:X,b=in:X"), HasSubstr("chip line 'X' already used by 'a'"));
  EXPECT_THAT(error_of("a=out:-1"), HasSubstr("offset must be 0 to 65535"));
  EXPECT_THAT(error_of("a=out:1x"), HasSubstr("offset must be a decimal number"));
  EXPECT_THAT(error_of("a=out:65536"), HasSubstr("offset must be 0 to 65535"));
  EXPECT_THAT(error_of("a=out:65535"), HasSubstr("no error"));
  EXPECT_THAT(error_of("a=out:1:inverted"), HasSubstr("the only flag is 'active_low'"));
  EXPECT_THAT(error_of("a"), HasSubstr("expected name=in|out:where"));
  EXPECT_THAT(error_of("a=out"), HasSubstr("expected name=in|out:where"));
  EXPECT_THAT(error_of("a=out:"), HasSubstr("expected a line offset or a chip line name"));
  EXPECT_THAT(error_of(std::string(31, 'a') + "=out:1"), HasSubstr("no error"));
  EXPECT_THAT(error_of(std::string(32, 'a') + "=out:1"), HasSubstr("name must be"));
}

TEST(GpioParams, SimBankLimit) {
  EXPECT_NO_THROW((void)sim_line_names(parse_line_specs("a=out:63")));
  EXPECT_THROW((void)sim_line_names(parse_line_specs("a=out:64")), GpioError);
}

TEST(GpioParams, UnknownBackendAndMissingSimBank) {
  GpioParams p = gpio_section().defaults();
  p.backend = "parport";
  EXPECT_THROW((void)open_chip(p), GpioError);
  p.backend = "sim";
  p.shm_name = "/fsae_gpio_test_never_created";
  try {
    (void)open_chip(p);
    FAIL() << "opened a missing bank";
  } catch (const GpioError& e) {
    EXPECT_THAT(e.what(), HasSubstr("gpio chip 'sim:/fsae_gpio_test_never_created'"));
  }
}

}  // namespace
}  // namespace fsae::drivers::gpio
