// Declarations: the defaults they give, and the mistakes they refuse at startup.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>

#include "sample_params.hpp"

namespace cfgtest {
namespace {

// what() of the logic_error that `declare` throws, or "" if it throws nothing.
std::string declaration_error(const std::function<void()>& declare) {
  try {
    declare();
  } catch (const std::logic_error& e) {
    return e.what();
  }
  return "";
}

TEST(ConfigDeclaration, DefaultsAreTheDeclaredValues) {
  const LoopConfig loop = loop_section().defaults();
  EXPECT_EQ(loop.rate_hz, 1000.0);
  EXPECT_EQ(loop.priority, 80);
  EXPECT_EQ(loop.overrun_budget_ns, 200'000);
  EXPECT_TRUE(loop.lock_memory);
  EXPECT_EQ(loop.log_level, "info");

  const GpsConfig gps = gps_section().defaults();
  EXPECT_EQ(gps.port, "/dev/ttyACM0");
  EXPECT_EQ(gps.baud, 115200);
  EXPECT_EQ(gps.timeout_s, 0.5);
}

TEST(ConfigDeclaration, BindWritesDefaultsIntoTheTarget) {
  LoopConfig loop{-1.0, -1, -1, false, "garbage"};
  cfg::Loader loader;
  loader.bind(loop_section(), loop);
  EXPECT_EQ(loop.rate_hz, 1000.0);
  EXPECT_EQ(loop.priority, 80);
  EXPECT_EQ(loop.overrun_budget_ns, 200'000);
  EXPECT_TRUE(loop.lock_memory);
  EXPECT_EQ(loop.log_level, "info");
}

TEST(ConfigDeclaration, SectionDeducesItsConfigType) {
  const cfg::Section section{
      "loop", {cfg::real("rate_hz", &LoopConfig::rate_hz, "Hz", 1, 2, 1, "Control loop rate")}};
  static_assert(std::is_same_v<decltype(section), const cfg::Section<LoopConfig>>);
  EXPECT_EQ(section.table(), "loop");
}

TEST(ConfigDeclaration, IntFieldMayUseTheWholeIntRange) {
  constexpr int64_t lo = std::numeric_limits<int>::min();
  constexpr int64_t hi = std::numeric_limits<int>::max();
  EXPECT_EQ(declaration_error([] {
              cfg::Section<LoopConfig>(
                  "loop", {cfg::integer("priority", &LoopConfig::priority, "", lo, hi, 0, "d")});
            }),
            "");
}

struct BadDeclaration {
  const char* name;
  std::function<void()> declare;
  const char* expected;  // the whole what()
};

TEST(ConfigDeclaration, RejectsEachKindOfMistakeNamingTheParam) {
  using L = LoopConfig;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const BadDeclaration cases[] = {
      {"real default below min",
       [] { cfg::Section<L>("loop", {cfg::real("rate_hz", &L::rate_hz, "Hz", 1, 10, 0.5, "d")}); },
       "config declaration [loop] 'rate_hz': default 0.5 is outside [1, 10]"},
      {"real default above max",
       [] { cfg::Section<L>("loop", {cfg::real("rate_hz", &L::rate_hz, "Hz", 1, 10, 11, "d")}); },
       "config declaration [loop] 'rate_hz': default 11 is outside [1, 10]"},
      {"integer default outside",
       [] { cfg::Section<L>("loop", {cfg::integer("priority", &L::priority, "", 1, 99, 0, "d")}); },
       "config declaration [loop] 'priority': default 0 is outside [1, 99]"},
      {"min above max",
       [] { cfg::Section<L>("loop", {cfg::integer("priority", &L::priority, "", 9, 1, 5, "d")}); },
       "config declaration [loop] 'priority': min is greater than max in [9, 1]"},
      {"nan default",
       [nan] {
         cfg::Section<L>("loop", {cfg::real("rate_hz", &L::rate_hz, "Hz", 1, 2, nan, "d")});
       },
       "config declaration [loop] 'rate_hz': min, max and default must be finite"},
      {"infinite max",
       [inf] {
         cfg::Section<L>("loop", {cfg::real("rate_hz", &L::rate_hz, "Hz", 1, inf, 1, "d")});
       },
       "config declaration [loop] 'rate_hz': min, max and default must be finite"},
      {"int field range too wide",
       [] {
         cfg::Section<L>("loop",
                         {cfg::integer("priority", &L::priority, "", 0,
                                       int64_t{std::numeric_limits<int>::max()} + 1, 0, "d")});
       },
       "config declaration [loop] 'priority': range [0, 2147483648] does not fit an int field"},
      {"text default not allowed",
       [] {
         cfg::Section<L>("loop",
                         {cfg::text("log_level", &L::log_level, "loud", {"info", "warn"}, "d")});
       },
       "config declaration [loop] 'log_level': default 'loud' is not one of {info, warn}"},
      {"allowed listed twice",
       [] {
         cfg::Section<L>("loop",
                         {cfg::text("log_level", &L::log_level, "info", {"info", "info"}, "d")});
       },
       "config declaration [loop] 'log_level': allowed value 'info' is listed twice"},
      {"duplicate key",
       [] {
         cfg::Section<L>("loop", {cfg::integer("priority", &L::priority, "", 1, 9, 1, "d"),
                                  cfg::real("priority", &L::rate_hz, "Hz", 1, 9, 1, "d")});
       },
       "config declaration [loop] 'priority': key is declared twice"},
      {"duplicate field",
       [] {
         cfg::Section<L>("loop", {cfg::real("rate_hz", &L::rate_hz, "Hz", 1, 9, 1, "d"),
                                  cfg::real("rate2_hz", &L::rate_hz, "Hz", 1, 9, 1, "d")});
       },
       "config declaration [loop] 'rate2_hz': writes the same field as 'rate_hz'"},
      {"key with a space",
       [] { cfg::Section<L>("loop", {cfg::real("rate hz", &L::rate_hz, "Hz", 1, 9, 1, "d")}); },
       "config declaration [loop] 'rate hz': key must be non-empty and use only A-Z a-z 0-9 _ -"},
      {"dotted key",
       [] { cfg::Section<L>("loop", {cfg::real("a.b", &L::rate_hz, "Hz", 1, 9, 1, "d")}); },
       "config declaration [loop] 'a.b': key must be non-empty and use only A-Z a-z 0-9 _ -"},
      {"null field",
       [] { cfg::Section<L>("loop", {cfg::real<L>("rate_hz", nullptr, "Hz", 1, 9, 1, "d")}); },
       "config declaration [loop] 'rate_hz': field pointer is null"},
      {"empty description",
       [] { cfg::Section<L>("loop", {cfg::real("rate_hz", &L::rate_hz, "Hz", 1, 9, 1, "")}); },
       "config declaration [loop] 'rate_hz': description must be one non-empty line"},
      {"two-line description",
       [] { cfg::Section<L>("loop", {cfg::real("rate_hz", &L::rate_hz, "Hz", 1, 9, 1, "a\nb")}); },
       "config declaration [loop] 'rate_hz': description must be one non-empty line"},
      {"empty table", [] { cfg::Section<L>("", {}); },
       "config declaration: table name '' must be dot-separated parts of A-Z a-z 0-9 _ -"},
      {"table ending in a dot", [] { cfg::Section<L>("drivers.", {}); },
       "config declaration: table name 'drivers.' must be dot-separated parts of A-Z a-z 0-9 _ -"},
      {"table with a space", [] { cfg::Section<L>("main loop", {}); },
       "config declaration: table name 'main loop' must be dot-separated parts of A-Z a-z 0-9 _ -"},
  };
  for (const auto& c : cases) {
    EXPECT_EQ(declaration_error(c.declare), c.expected) << c.name;
  }
}

TEST(ConfigDeclaration, LoaderRefusesATableBoundTwice) {
  LoopConfig a{};
  LoopConfig b{};
  cfg::Loader loader;
  loader.bind(loop_section(), a);
  EXPECT_EQ(declaration_error([&] { loader.bind(loop_section(), b); }),
            "config: table [loop] is bound twice");
}

TEST(ConfigDeclaration, LoaderRefusesAKeyAndATableOfTheSameName) {
  struct Drivers {
    bool gps;
  };
  const cfg::Section<Drivers> drivers{"drivers",
                                      {cfg::flag("gps", &Drivers::gps, true, "GPS present")}};
  Drivers d{};
  GpsConfig gps{};
  cfg::Loader loader;
  loader.bind(drivers, d);
  EXPECT_EQ(declaration_error([&] { loader.bind(gps_section(), gps); }),
            "config: table [drivers.gps] and table [drivers] claim the same name for a key and a "
            "table");
}

}  // namespace
}  // namespace cfgtest
