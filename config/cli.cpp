#include "config/cli.hpp"

#include <ostream>
#include <string_view>

namespace fsae::config {
namespace {

std::string_view trim(std::string_view text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string_view::npos) {
    return {};
  }
  const auto last = text.find_last_not_of(" \t");
  return text.substr(first, last - first + 1);
}

}  // namespace

void add_config_options(CLI::App& app, CliOptions& out) {
  app.add_option("--config", out.config_file,
                 "TOML file of parameter values; unknown keys and bad values are errors")
      ->type_name("FILE");
  app.add_flag("--print-config", out.print_config,
               "Print the effective configuration (TOML, with units and ranges) and exit");
  // One pair per --set, so a positional argument after it is never swallowed as a second pair.
  app.add_option("--set", out.overrides,
                 "Override one parameter after the file, e.g. --set loop.rate_hz=500; repeatable")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);
}

bool apply_config_options(const CliOptions& options, Loader& loader, std::ostream& out) {
  if (!options.config_file.empty()) {
    loader.load_file(options.config_file);
  }
  for (const std::string& item : options.overrides) {
    const auto eq = item.find('=');
    const std::string_view key = trim(std::string_view(item).substr(0, eq));
    if (eq == std::string::npos || key.empty()) {
      throw ConfigError("command line: --set '" + item + "' is not KEY=VALUE", "command line", 0,
                        std::string(key));
    }
    loader.set(key, trim(std::string_view(item).substr(eq + 1)), "command line");
  }
  if (options.print_config) {
    loader.print(out);
    return true;
  }
  return false;
}

}  // namespace fsae::config
