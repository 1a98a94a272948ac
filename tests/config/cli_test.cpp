// --config, --print-config and --set as an executable's main sees them, parsed by CLI11.
#include "config/cli.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "sample_params.hpp"

namespace cfgtest {
namespace {

// Parses argv like main() does; a positional "input" checks --set does not swallow it.
struct Cli {
  CLI::App app{"test program"};
  cfg::CliOptions options;
  std::string input;
  Cli() {
    cfg::add_config_options(app, options);
    app.add_option("input", input);
  }
  void parse(std::vector<std::string> args) {
    std::vector<const char*> argv{"prog"};
    for (const auto& a : args) {
      argv.push_back(a.c_str());
    }
    app.parse(static_cast<int>(argv.size()), argv.data());
  }
};

TEST(ConfigCli, AbsentOptionsLeaveDefaults) {
  Cli cli;
  cli.parse({});
  EXPECT_EQ(cli.options.config_file, "");
  EXPECT_FALSE(cli.options.print_config);
  EXPECT_TRUE(cli.options.overrides.empty());
}

TEST(ConfigCli, ParsesEveryOption) {
  Cli cli;
  cli.parse({"--config", "car.toml", "--set", "loop.rate_hz=500", "--print-config", "--set",
             "loop.priority=10", "capture.bin"});
  EXPECT_EQ(cli.options.config_file, "car.toml");
  EXPECT_TRUE(cli.options.print_config);
  EXPECT_EQ(cli.options.overrides,
            (std::vector<std::string>{"loop.rate_hz=500", "loop.priority=10"}));
  EXPECT_EQ(cli.input, "capture.bin");
}

TEST(ConfigCli, OptionsThatNeedAValueRefuseToGoWithout) {
  Cli a;
  EXPECT_THROW(a.parse({"--config"}), CLI::ParseError);
  Cli b;
  EXPECT_THROW(b.parse({"--set"}), CLI::ParseError);
}

TEST(ConfigCli, HelpListsTheOptions) {
  Cli cli;
  const std::string help = cli.app.help();
  EXPECT_NE(help.find("--config FILE"), std::string::npos) << help;
  EXPECT_NE(help.find("--print-config"), std::string::npos) << help;
  EXPECT_NE(help.find("--set KEY=VALUE"), std::string::npos) << help;
}

TEST(ConfigCli, FileThenOverridesInOrder) {
  TempDir dir;
  const auto file = dir.write("car.toml", "[loop]\nrate_hz = 500\npriority = 10\n");
  Cli cli;
  cli.parse(
      {"--config", file.string(), "--set", "loop.rate_hz=250", "--set", "loop.rate_hz = 300"});
  Bound bound;
  std::ostringstream out;
  EXPECT_FALSE(cfg::apply_config_options(cli.options, bound.loader, out));
  EXPECT_EQ(out.str(), "");
  EXPECT_EQ(bound.loop.rate_hz, 300.0);
  EXPECT_EQ(bound.loop.priority, 10);
}

TEST(ConfigCli, PrintConfigPrintsLoadableEffectiveValues) {
  Cli cli;
  cli.parse({"--print-config", "--set", "drivers.gps.baud=9600"});
  Bound bound;
  std::ostringstream out;
  EXPECT_TRUE(cfg::apply_config_options(cli.options, bound.loader, out));
  EXPECT_NE(out.str().find("# integer, baud, [4800, 921600], default 115200, from command line\n"
                           "baud = 9600\n"),
            std::string::npos)
      << out.str();
  Bound copy;
  copy.loader.load_string(out.str(), "printed.toml");
  EXPECT_EQ(copy.gps.baud, 9600);
}

TEST(ConfigCli, SetWithoutEqualsOrKey) {
  for (const char* item : {"loop.rate_hz", "=5"}) {
    Cli cli;
    cli.parse({"--set", item});
    Bound bound;
    std::ostringstream out;
    const auto e =
        expect_config_error([&] { cfg::apply_config_options(cli.options, bound.loader, out); });
    EXPECT_EQ(std::string(e.what()),
              std::string("command line: --set '") + item + "' is not KEY=VALUE");
    EXPECT_EQ(e.source, "command line");
  }
}

TEST(ConfigCli, SetUnknownKeyOrBadValue) {
  Cli cli;
  cli.parse({"--set", "loop.rate=5"});
  Bound bound;
  std::ostringstream out;
  const auto e =
      expect_config_error([&] { cfg::apply_config_options(cli.options, bound.loader, out); });
  EXPECT_EQ(e.key, "loop.rate");
  EXPECT_EQ(std::string(e.what()).rfind("command line: unknown key 'loop.rate' (known keys", 0),
            0u);

  Cli bad;
  bad.parse({"--print-config", "--set", "loop.rate_hz=0"});
  Bound other;
  const auto f =
      expect_config_error([&] { cfg::apply_config_options(bad.options, other.loader, out); });
  EXPECT_STREQ(f.what(), "command line: key 'loop.rate_hz': 0 is out of range [1, 10000] Hz");
  EXPECT_EQ(out.str(), "");
}

TEST(ConfigCli, BadFileIsAConfigErrorNamingIt) {
  TempDir dir;
  const auto file = dir.write("car.toml", "[loop]\npriority = \"high\"\n");
  Cli cli;
  cli.parse({"--config", file.string(), "--print-config"});
  Bound bound;
  std::ostringstream out;
  const auto e =
      expect_config_error([&] { cfg::apply_config_options(cli.options, bound.loader, out); });
  EXPECT_EQ(std::string(e.what()),
            file.string() + ":2: key 'loop.priority': expected an integer, got a string");
  EXPECT_EQ(out.str(), "");
}

}  // namespace
}  // namespace cfgtest
