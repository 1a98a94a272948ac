// All-or-nothing loads, layering, and print -> load giving back identical values.
#include <gtest/gtest.h>

#include <sstream>

#include "sample_params.hpp"

namespace cfgtest {
namespace {

void expect_loop_eq(const LoopConfig& a, const LoopConfig& b) {
  EXPECT_EQ(a.rate_hz, b.rate_hz);
  EXPECT_EQ(a.priority, b.priority);
  EXPECT_EQ(a.overrun_budget_ns, b.overrun_budget_ns);
  EXPECT_EQ(a.lock_memory, b.lock_memory);
  EXPECT_EQ(a.log_level, b.log_level);
}

void expect_gps_eq(const GpsConfig& a, const GpsConfig& b) {
  EXPECT_EQ(a.port, b.port);
  EXPECT_EQ(a.baud, b.baud);
  EXPECT_EQ(a.timeout_s, b.timeout_s);
}

std::string printed(const cfg::Loader& loader) {
  std::ostringstream out;
  loader.print(out);
  return out.str();
}

TEST(ConfigAllOrNothing, OneBadValueLeavesEveryTargetUnchanged) {
  for (const char* bad : {"priority = 100", "bogus = 1", "log_level = 7"}) {
    Bound bound;
    const std::string text = std::string("[drivers.gps]\nbaud = 9600\nport = \"/dev/x\"\n") +
                             "[loop]\nrate_hz = 500\n" + bad + "\nlock_memory = false\n";
    EXPECT_THROW(bound.loader.load_string(text, "fsae.toml"), cfg::ConfigError) << bad;
    expect_loop_eq(bound.loop, loop_section().defaults());
    expect_gps_eq(bound.gps, gps_section().defaults());
    for (const auto& p : bound.loader.params()) {
      EXPECT_EQ(p.origin, "default") << p.key;
    }
  }
}

TEST(ConfigAllOrNothing, FailedLoadKeepsTheValuesOfAnEarlierLoad) {
  Bound bound;
  bound.loader.load_string("[loop]\nrate_hz = 500\n", "first.toml");
  EXPECT_THROW(bound.loader.load_string("[loop]\nrate_hz = 600\npriority = 0\n", "second.toml"),
               cfg::ConfigError);
  EXPECT_EQ(bound.loop.rate_hz, 500.0);
  EXPECT_EQ(bound.loop.priority, 80);
  EXPECT_EQ(
      printed(bound.loader).rfind("# Effective configuration from: defaults, first.toml.\n", 0),
      0u);
}

TEST(ConfigLayering, LaterLoadsChangeOnlyTheKeysTheyName) {
  Bound bound;
  bound.loader.load_string("[loop]\nrate_hz = 500\npriority = 20\n", "base.toml");
  bound.loader.load_string("[loop]\npriority = 30\n", "track.toml");
  bound.loader.set("drivers.gps.baud", "9600");
  EXPECT_EQ(bound.loop.rate_hz, 500.0);
  EXPECT_EQ(bound.loop.priority, 30);
  EXPECT_EQ(bound.gps.baud, 9600);
  const auto info = bound.loader.params();
  ASSERT_EQ(info.size(), 8u);
  EXPECT_EQ(info[0].origin, "base.toml:2");
  EXPECT_EQ(info[1].origin, "track.toml:2");
  EXPECT_EQ(info[2].origin, "default");
  EXPECT_EQ(info[6].origin, "command line");
}

TEST(ConfigParams, DescribeEveryParamInBindOrder) {
  Bound bound;
  bound.loader.set("loop.log_level", "warn");
  const auto info = bound.loader.params();
  ASSERT_EQ(info.size(), 8u);
  EXPECT_EQ(info[0].key, "loop.rate_hz");
  EXPECT_EQ(info[0].type, "real");
  EXPECT_EQ(info[0].unit, "Hz");
  EXPECT_EQ(info[0].range, "[1, 10000]");
  EXPECT_EQ(info[0].default_text, "1000.0");
  EXPECT_EQ(info[0].value_text, "1000.0");
  EXPECT_EQ(info[0].description, "Control loop rate");
  EXPECT_EQ(info[3].type, "flag");
  EXPECT_EQ(info[3].range, "true or false");
  EXPECT_EQ(info[4].range, "one of {trace, debug, info, warn, error}");
  EXPECT_EQ(info[4].default_text, "\"info\"");
  EXPECT_EQ(info[4].value_text, "\"warn\"");
  EXPECT_EQ(info[5].key, "drivers.gps.port");
  EXPECT_EQ(info[5].range, "any string");
  EXPECT_EQ(info[6].type, "integer");
  EXPECT_EQ(info[6].range, "[4800, 921600]");
}

TEST(ConfigPrint, EachKeyHasItsDescriptionTypeUnitRangeAndDefault) {
  Bound bound;
  bound.loader.load_string("[loop]\nrate_hz = 500\n", "fsae.toml");
  const std::string text = printed(bound.loader);
  EXPECT_NE(text.find("\n[loop]\n"
                      "# Control loop rate\n"
                      "# real, Hz, [1, 10000], default 1000.0, from fsae.toml:2\n"
                      "rate_hz = 500.0\n"
                      "# SCHED_FIFO priority of the loop thread\n"
                      "# integer, [1, 99], default 80\n"
                      "priority = 80\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("# flag, true or false, default true\nlock_memory = true\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("\n[drivers.gps]\n# Serial device of the receiver\n"
                      "# text, any string, default \"/dev/ttyACM0\"\nport = \"/dev/ttyACM0\"\n"),
            std::string::npos)
      << text;
}

TEST(ConfigPrint, RoundTripGivesIdenticalValues) {
  Bound original;
  // Values chosen to break naive printing: a real that needs 17 digits, an integer-valued real,
  // and a string with quotes, escapes, control bytes and UTF-8.
  original.loader.set("loop.rate_hz", "250");
  original.loader.set("loop.priority", "1");
  original.loader.set("loop.overrun_budget_ns", "5000000");
  original.loader.set("loop.lock_memory", "false");
  original.loader.set("loop.log_level", "trace");
  original.loader.set("drivers.gps.port", "a\"b\\c\td\ne\x01\x7f é");
  original.loader.set("drivers.gps.baud", "921600");
  original.loader.set("drivers.gps.timeout_s", "0.30000000000000004");
  const std::string first = printed(original.loader);

  TempDir dir;
  Bound copy;
  copy.loader.load_file(dir.write("printed.toml", first));
  expect_loop_eq(copy.loop, original.loop);
  expect_gps_eq(copy.gps, original.gps);
  EXPECT_EQ(copy.gps.port, "a\"b\\c\td\ne\x01\x7f é");

  // Apart from the origins in the comments, printing the copy reproduces the printout.
  const auto a = original.loader.params();
  const auto b = copy.loader.params();
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].value_text, b[i].value_text) << a[i].key;
  }
}

TEST(ConfigPrint, DefaultsRoundTripToo) {
  Bound original;
  Bound copy;
  copy.loader.load_string(printed(original.loader), "printed.toml");
  expect_loop_eq(copy.loop, original.loop);
  expect_gps_eq(copy.gps, original.gps);
}

}  // namespace
}  // namespace cfgtest
