// Every way a file can be wrong, and the file:line, key and range each message must carry.
#include <gtest/gtest.h>

#include "sample_params.hpp"

namespace cfgtest {
namespace {

constexpr const char* kLoopKeys =
    "(known keys in [loop]: rate_hz, priority, overrun_budget_ns, lock_memory, log_level)";

class ConfigLoadErrors : public ::testing::Test {
 protected:
  cfg::ConfigError load_error(const std::string& text) {
    return expect_config_error([&] { bound_.loader.load_string(text, "fsae.toml"); });
  }
  Bound bound_;
};

TEST_F(ConfigLoadErrors, UnknownKeyInAKnownTable) {
  const auto e = load_error("[loop]\nrate_hz = 500\nrate = 3\n");
  EXPECT_EQ(std::string(e.what()),
            std::string("fsae.toml:3: unknown key 'loop.rate' ") + kLoopKeys);
  EXPECT_EQ(e.source, "fsae.toml");
  EXPECT_EQ(e.line, 3);
  EXPECT_EQ(e.key, "loop.rate");
}

TEST_F(ConfigLoadErrors, UnknownTable) {
  const auto e = load_error("\n[lop]\nrate_hz = 1\n");
  EXPECT_STREQ(e.what(), "fsae.toml:2: unknown table 'lop' (known tables: [loop], [drivers.gps])");
  EXPECT_EQ(e.line, 2);
  EXPECT_EQ(e.key, "lop");
}

TEST_F(ConfigLoadErrors, KeyOutsideAnyTable) {
  const auto e = load_error("rate_hz = 1\n");
  EXPECT_STREQ(e.what(),
               "fsae.toml:1: unknown key 'rate_hz' (known tables: [loop], [drivers.gps])");
}

TEST_F(ConfigLoadErrors, UnknownChildOfAParentTableListsItsChildren) {
  const auto e = load_error("[drivers.imu]\nrate_hz = 1\n");
  EXPECT_STREQ(e.what(), "fsae.toml:1: unknown table 'drivers.imu' (known tables: [drivers.gps])");
}

TEST_F(ConfigLoadErrors, KeyInAParentTableIsUnknown) {
  const auto e = load_error("[drivers]\nbaud = 9600\n");
  EXPECT_STREQ(e.what(), "fsae.toml:2: unknown key 'drivers.baud' (known tables: [drivers.gps])");
}

TEST_F(ConfigLoadErrors, ParentTableItselfIsAccepted) {
  bound_.loader.load_string("[drivers]\n[drivers.gps]\nbaud = 9600\n", "fsae.toml");
  EXPECT_EQ(bound_.gps.baud, 9600);
}

TEST_F(ConfigLoadErrors, DottedKeysAndInlineTablesReachTheSameParams) {
  bound_.loader.load_string("loop.rate_hz = 250\ndrivers.gps = { baud = 9600 }\n", "fsae.toml");
  EXPECT_EQ(bound_.loop.rate_hz, 250.0);
  EXPECT_EQ(bound_.gps.baud, 9600);
}

TEST_F(ConfigLoadErrors, OutOfRangeGivesValueRangeAndUnit) {
  const auto e = load_error("[loop]\n\nrate_hz = 20000\n");
  EXPECT_STREQ(e.what(), "fsae.toml:3: key 'loop.rate_hz': 20000 is out of range [1, 10000] Hz");
  EXPECT_EQ(e.line, 3);
  EXPECT_EQ(e.key, "loop.rate_hz");
}

TEST_F(ConfigLoadErrors, OutOfRangeWithoutUnitHasNoTrailingSpace) {
  const auto e = load_error("[loop]\npriority = 100\n");
  EXPECT_STREQ(e.what(), "fsae.toml:2: key 'loop.priority': 100 is out of range [1, 99]");
}

TEST_F(ConfigLoadErrors, NestedSectionKeyIsDotted) {
  const auto e = load_error("[drivers.gps]\ntimeout_s = 0.01\n");
  EXPECT_STREQ(e.what(),
               "fsae.toml:2: key 'drivers.gps.timeout_s': 0.01 is out of range [0.05, 5] s");
  EXPECT_EQ(e.key, "drivers.gps.timeout_s");
}

TEST_F(ConfigLoadErrors, WrongTypes) {
  const struct {
    const char* text;
    const char* expected;
  } cases[] = {
      {"[loop]\npriority = \"high\"",
       "fsae.toml:2: key 'loop.priority': expected an integer, got a string"},
      {"[loop]\npriority = 5.0",
       "fsae.toml:2: key 'loop.priority': expected an integer, got a floating-point number"},
      {"[loop]\nrate_hz = true",
       "fsae.toml:2: key 'loop.rate_hz': expected a number, got a boolean"},
      {"[loop]\nrate_hz = [1, 2]",
       "fsae.toml:2: key 'loop.rate_hz': expected a number, got an array"},
      {"[loop]\nlock_memory = 1",
       "fsae.toml:2: key 'loop.lock_memory': expected a boolean, got an integer"},
      {"[loop]\nlog_level = 3",
       "fsae.toml:2: key 'loop.log_level': expected a string, got an integer"},
      {"[loop]\nlog_level = 2024-01-01",
       "fsae.toml:2: key 'loop.log_level': expected a string, got a date"},
      {"[loop]\nrate_hz = { a = 1 }",
       "fsae.toml:2: key 'loop.rate_hz': expected a number, got a table"},
      {"loop = 5", "fsae.toml:1: key 'loop': expected a table, got an integer"},
      {"[[loop]]\nrate_hz = 1", "fsae.toml:1: key 'loop': expected a table, got an array"},
  };
  for (const auto& c : cases) {
    Bound fresh;
    const auto e = expect_config_error([&] { fresh.loader.load_string(c.text, "fsae.toml"); });
    EXPECT_STREQ(e.what(), c.expected) << c.text;
  }
}

TEST_F(ConfigLoadErrors, TextNotInTheAllowedList) {
  const auto e = load_error("[loop]\nlog_level = \"verbose\"\n");
  EXPECT_STREQ(e.what(),
               "fsae.toml:2: key 'loop.log_level': 'verbose' is not one of: trace, "
               "debug, info, warn, error");
}

TEST_F(ConfigLoadErrors, NonFiniteRealsAreRejected) {
  for (const char* value : {"nan", "+nan", "inf", "-inf"}) {
    Bound fresh;
    const auto e = expect_config_error(
        [&] { fresh.loader.load_string(std::string("[loop]\nrate_hz = ") + value, "fsae.toml"); });
    EXPECT_EQ(e.line, 2) << value;
    EXPECT_NE(std::string(e.what()).find("is not a finite number"), std::string::npos) << e.what();
  }
}

TEST_F(ConfigLoadErrors, SyntaxErrorHasLineAndColumn) {
  const auto e = load_error("[loop]\nrate_hz = = 5\n");
  EXPECT_EQ(e.line, 2);
  EXPECT_GT(e.column, 0);
  EXPECT_EQ(e.key, "");
  const std::string prefix = "fsae.toml:2:" + std::to_string(e.column) + ": TOML syntax error: ";
  EXPECT_EQ(std::string(e.what()).substr(0, prefix.size()), prefix) << e.what();
}

TEST_F(ConfigLoadErrors, DuplicateKeyIsASyntaxError) {
  const auto e = load_error("[loop]\nrate_hz = 5\nrate_hz = 6\n");
  EXPECT_EQ(e.line, 3);
  EXPECT_NE(std::string(e.what()).find("TOML syntax error"), std::string::npos) << e.what();
}

TEST_F(ConfigLoadErrors, EveryBadValueIsReportedInFileOrder) {
  // toml++ iterates keys sorted, so "priority" would come first without reordering by line.
  const auto e = load_error("[loop]\nrate_hz = 0\npriority = 100\nbogus = 1\n");
  EXPECT_STREQ(e.what(),
               "fsae.toml:2: key 'loop.rate_hz': 0 is out of range [1, 10000] Hz\n"
               "fsae.toml:3: key 'loop.priority': 100 is out of range [1, 99]\n"
               "fsae.toml:4: unknown key 'loop.bogus' (known keys in [loop]: rate_hz, priority, "
               "overrun_budget_ns, lock_memory, log_level)");
  EXPECT_EQ(e.line, 2);
  EXPECT_EQ(e.key, "loop.rate_hz");
}

TEST_F(ConfigLoadErrors, FileMessagesStartWithThePathAsGiven) {
  TempDir dir;
  const auto path = dir.write("fsae.toml", "[drivers.gps]\nbaud = 1200\n");
  const auto e = expect_config_error([&] { bound_.loader.load_file(path); });
  EXPECT_EQ(std::string(e.what()), path.string() +
                                       ":2: key 'drivers.gps.baud': 1200 is out of range "
                                       "[4800, 921600] baud");
  EXPECT_EQ(e.source, path.string());
  EXPECT_EQ(e.line, 2);
}

TEST_F(ConfigLoadErrors, MissingFileAndDirectory) {
  TempDir dir;
  const auto missing = dir.path() / "nope.toml";
  const auto e = expect_config_error([&] { bound_.loader.load_file(missing); });
  EXPECT_EQ(std::string(e.what()), missing.string() + ": cannot open: No such file or directory");
  EXPECT_EQ(e.line, 0);

  const auto d = expect_config_error([&] { bound_.loader.load_file(dir.path()); });
  EXPECT_EQ(std::string(d.what()), dir.path().string() + ": cannot read: is a directory");
}

TEST_F(ConfigLoadErrors, EmptyFileChangesNothing) {
  bound_.loader.load_string("# nothing set\n", "empty.toml");
  EXPECT_EQ(bound_.loop.rate_hz, 1000.0);
  EXPECT_EQ(bound_.gps.port, "/dev/ttyACM0");
}

}  // namespace
}  // namespace cfgtest
