// Just inside and just outside every declared limit, from a file and from the command line.
// The limits are written here again on purpose: a wrong declaration must fail these tests.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "sample_params.hpp"

namespace cfgtest {
namespace {

// %.17g reads back to the same double, so "just outside" stays one ulp outside.
std::string exact(double value) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", value);
  return buf;
}

double below(double x) {
  return std::nextafter(x, -std::numeric_limits<double>::infinity());
}
double above(double x) {
  return std::nextafter(x, std::numeric_limits<double>::infinity());
}

struct Case {
  std::string table;
  std::string key;
  std::string value;
  bool accepted;
};

std::vector<Case> sweep() {
  std::vector<Case> cases;
  const auto real = [&](const char* table, const char* key, double lo, double hi) {
    cases.push_back({table, key, exact(below(lo)), false});
    cases.push_back({table, key, exact(lo), true});
    cases.push_back({table, key, exact(hi), true});
    cases.push_back({table, key, exact(above(hi)), false});
  };
  const auto integer = [&](const char* table, const char* key, int64_t lo, int64_t hi) {
    cases.push_back({table, key, std::to_string(lo - 1), false});
    cases.push_back({table, key, std::to_string(lo), true});
    cases.push_back({table, key, std::to_string(hi), true});
    cases.push_back({table, key, std::to_string(hi + 1), false});
  };
  real("loop", "rate_hz", 1.0, 10000.0);
  integer("loop", "priority", 1, 99);
  integer("loop", "overrun_budget_ns", 0, 5'000'000);
  integer("drivers.gps", "baud", 4800, 921600);
  real("drivers.gps", "timeout_s", 0.05, 5.0);
  return cases;
}

TEST(ConfigBoundaries, FileValuesJustInsideAndJustOutside) {
  for (const auto& c : sweep()) {
    Bound bound;
    const std::string text = "[" + c.table + "]\n" + c.key + " = " + c.value + "\n";
    SCOPED_TRACE(text);
    if (c.accepted) {
      EXPECT_NO_THROW(bound.loader.load_string(text, "b.toml"));
      const auto info = bound.loader.params();
      const auto it = std::find_if(info.begin(), info.end(), [&](const cfg::ParamInfo& p) {
        return p.key == c.table + "." + c.key;
      });
      ASSERT_NE(it, info.end());
      EXPECT_EQ(it->origin, "b.toml:2");
    } else {
      const auto e = expect_config_error([&] { bound.loader.load_string(text, "b.toml"); });
      EXPECT_EQ(e.line, 2);
      EXPECT_EQ(e.key, c.table + "." + c.key);
      EXPECT_NE(std::string(e.what()).find("is out of range"), std::string::npos) << e.what();
    }
  }
}

TEST(ConfigBoundaries, CommandLineValuesJustInsideAndJustOutside) {
  for (const auto& c : sweep()) {
    Bound bound;
    const std::string key = c.table + "." + c.key;
    SCOPED_TRACE(key + "=" + c.value);
    if (c.accepted) {
      EXPECT_NO_THROW(bound.loader.set(key, c.value));
    } else {
      const auto e = expect_config_error([&] { bound.loader.set(key, c.value); });
      EXPECT_NE(std::string(e.what()).find("is out of range"), std::string::npos) << e.what();
    }
  }
}

TEST(ConfigBoundaries, AcceptedRealsAreStoredExactly) {
  Bound bound;
  bound.loader.load_string("[drivers.gps]\ntimeout_s = " + exact(0.05) + "\n", "b.toml");
  EXPECT_EQ(bound.gps.timeout_s, 0.05);
  bound.loader.load_string("[loop]\nrate_hz = " + exact(10000.0) + "\n", "b.toml");
  EXPECT_EQ(bound.loop.rate_hz, 10000.0);
}

TEST(ConfigBoundaries, RangeInMessagesIsTheDeclaredOne) {
  Bound bound;
  const auto e = expect_config_error([&] { bound.loader.set("loop.overrun_budget_ns", "-1"); });
  EXPECT_STREQ(e.what(),
               "command line: key 'loop.overrun_budget_ns': -1 is out of range [0, 5000000] ns");
}

struct Wide {
  int counts;
  int64_t ticks;
};

TEST(ConfigBoundaries, IntFieldsRejectValuesThatOverflowInt) {
  const cfg::Section<Wide> section{
      "wide",
      {cfg::integer("counts", &Wide::counts, "", std::numeric_limits<int>::min(),
                    std::numeric_limits<int>::max(), 0, "Counts in an int field"),
       cfg::integer("ticks", &Wide::ticks, "", std::numeric_limits<int64_t>::min(),
                    std::numeric_limits<int64_t>::max(), 0, "Ticks in an int64 field")}};
  const struct {
    const char* text;
    bool accepted;
  } cases[] = {
      {"counts = 2147483647", true},          {"counts = 2147483648", false},
      {"counts = -2147483648", true},         {"counts = -2147483649", false},
      {"ticks = 9223372036854775807", true},  {"ticks = -9223372036854775808", true},
      {"ticks = 9223372036854775808", false},  // beyond int64: toml++ rejects it as syntax
  };
  for (const auto& c : cases) {
    Wide wide{};
    cfg::Loader loader;
    loader.bind(section, wide);
    const std::string text = std::string("[wide]\n") + c.text;
    if (c.accepted) {
      EXPECT_NO_THROW(loader.load_string(text, "w.toml")) << c.text;
    } else {
      EXPECT_THROW(loader.load_string(text, "w.toml"), cfg::ConfigError) << c.text;
      EXPECT_EQ(wide.counts, 0) << c.text;
    }
  }
  Wide wide{};
  cfg::Loader loader;
  loader.bind(section, wide);
  loader.load_string("[wide]\ncounts = -2147483648\nticks = 9223372036854775807", "w.toml");
  EXPECT_EQ(wide.counts, std::numeric_limits<int>::min());
  EXPECT_EQ(wide.ticks, std::numeric_limits<int64_t>::max());
}

}  // namespace
}  // namespace cfgtest
