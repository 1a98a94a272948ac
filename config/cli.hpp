// The command-line face of config/: every executable takes --config, --print-config and --set.
#pragma once

#include <CLI/CLI.hpp>
#include <iosfwd>
#include <string>
#include <vector>

#include "config/params.hpp"

namespace fsae::config {

struct CliOptions {
  std::string config_file;
  bool print_config = false;
  std::vector<std::string> overrides;  // "KEY=VALUE", applied in order after the file
};

// Adds --config FILE, --print-config and --set KEY=VALUE (repeatable, one pair per --set).
void add_config_options(CLI::App& app, CliOptions& out);

// Loads the file if given, then applies the overrides in order. If print_config is set, prints
// the effective config to `out` and returns true: the caller then exits 0. Throws ConfigError.
bool apply_config_options(const CliOptions& options, Loader& loader, std::ostream& out);

}  // namespace fsae::config
