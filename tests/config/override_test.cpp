// Loader::set: command-line overrides get the checks a file value gets, with no line number.
#include <gtest/gtest.h>

#include "sample_params.hpp"

namespace cfgtest {
namespace {

class ConfigOverride : public ::testing::Test {
 protected:
  cfg::ConfigError set_error(const std::string& key, const std::string& value) {
    return expect_config_error([&] { bound_.loader.set(key, value); });
  }
  Bound bound_;
};

TEST_F(ConfigOverride, SetsEachKind) {
  bound_.loader.set("loop.rate_hz", "250.5");
  bound_.loader.set("loop.priority", "10");
  bound_.loader.set("loop.overrun_budget_ns", "1_000");
  bound_.loader.set("loop.lock_memory", "false");
  bound_.loader.set("loop.log_level", "debug");
  bound_.loader.set("drivers.gps.port", "/dev/ttyUSB1");
  EXPECT_EQ(bound_.loop.rate_hz, 250.5);
  EXPECT_EQ(bound_.loop.priority, 10);
  EXPECT_EQ(bound_.loop.overrun_budget_ns, 1000);
  EXPECT_FALSE(bound_.loop.lock_memory);
  EXPECT_EQ(bound_.loop.log_level, "debug");
  EXPECT_EQ(bound_.gps.port, "/dev/ttyUSB1");
}

TEST_F(ConfigOverride, IntegerTextIsAcceptedForAReal) {
  bound_.loader.set("drivers.gps.timeout_s", "2");
  EXPECT_EQ(bound_.gps.timeout_s, 2.0);
}

TEST_F(ConfigOverride, QuotedTextIsReadAsATomlString) {
  bound_.loader.set("drivers.gps.port", R"("/dev/tty\tX")");
  EXPECT_EQ(bound_.gps.port, "/dev/tty\tX");
  bound_.loader.set("drivers.gps.port", "");
  EXPECT_EQ(bound_.gps.port, "");
}

TEST_F(ConfigOverride, OutOfRangeNamesTheCommandLine) {
  const auto e = set_error("loop.rate_hz", "20000");
  EXPECT_STREQ(e.what(), "command line: key 'loop.rate_hz': 20000 is out of range [1, 10000] Hz");
  EXPECT_EQ(e.source, "command line");
  EXPECT_EQ(e.line, 0);
  EXPECT_EQ(e.key, "loop.rate_hz");
  EXPECT_EQ(bound_.loop.rate_hz, 1000.0);
}

TEST_F(ConfigOverride, CustomSourceName) {
  const auto e = expect_config_error([&] { bound_.loader.set("loop.priority", "0", "env"); });
  EXPECT_STREQ(e.what(), "env: key 'loop.priority': 0 is out of range [1, 99]");
}

TEST_F(ConfigOverride, WrongTypes) {
  const struct {
    const char* key;
    const char* value;
    const char* expected;
  } cases[] = {
      {"loop.priority", "abc", "command line: key 'loop.priority': expected an integer, got 'abc'"},
      {"loop.priority", "", "command line: key 'loop.priority': expected an integer, got ''"},
      {"loop.priority", "2.5",
       "command line: key 'loop.priority': expected an integer, got a floating-point number"},
      {"loop.priority", "\"5\"",
       "command line: key 'loop.priority': expected an integer, got a string"},
      {"loop.priority", "99999999999999999999",
       "command line: key 'loop.priority': expected an integer, got '99999999999999999999'"},
      {"loop.lock_memory", "yes",
       "command line: key 'loop.lock_memory': expected a boolean, got 'yes'"},
      {"loop.lock_memory", "1",
       "command line: key 'loop.lock_memory': expected a boolean, got an integer"},
      {"loop.rate_hz", "nan", "command line: key 'loop.rate_hz': nan is not a finite number"},
      {"loop.rate_hz", "-inf", "command line: key 'loop.rate_hz': -inf is not a finite number"},
      {"loop.log_level", "verbose",
       "command line: key 'loop.log_level': 'verbose' is not one of: trace, debug, info, warn, "
       "error"},
      // One override must not be able to set a second key.
      {"loop.priority", "5\nrate_hz = 3",
       "command line: key 'loop.priority': expected an integer, got '5\nrate_hz = 3'"},
  };
  for (const auto& c : cases) {
    const auto e = set_error(c.key, c.value);
    EXPECT_STREQ(e.what(), c.expected) << c.key << "=" << c.value;
  }
  EXPECT_EQ(bound_.loop.priority, 80);
  EXPECT_EQ(bound_.loop.rate_hz, 1000.0);
}

TEST_F(ConfigOverride, UnknownKeys) {
  EXPECT_STREQ(set_error("loop.rate", "1").what(),
               "command line: unknown key 'loop.rate' (known keys in [loop]: rate_hz, priority, "
               "overrun_budget_ns, lock_memory, log_level)");
  EXPECT_STREQ(set_error("rate_hz", "1").what(),
               "command line: unknown key 'rate_hz' (known tables: [loop], [drivers.gps])");
  EXPECT_STREQ(set_error("drivers.baud", "1").what(),
               "command line: unknown key 'drivers.baud' (known tables: [drivers.gps])");
  EXPECT_STREQ(set_error("", "1").what(),
               "command line: unknown key '' (known tables: [loop], [drivers.gps])");
  const auto e = set_error("loop.rate", "1");
  EXPECT_EQ(e.key, "loop.rate");
  EXPECT_EQ(e.line, 0);
}

}  // namespace
}  // namespace cfgtest
