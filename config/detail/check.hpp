// Internal to fsae_config: whether one TOML value is acceptable for one parameter.
#pragma once

#include <toml++/toml.h>

#include <optional>
#include <string>
#include <string_view>

#include "config/params.hpp"

namespace fsae::config::detail {

// Either a value that passed every check or the reason it failed. The reason has no
// "file:line: key" prefix; the caller knows where the value came from.
struct Checked {
  std::optional<Value> value;
  std::string error;
};

Checked check_node(const ParamSpec& spec, const toml::node& node);
// A command-line value: the same checks as check_node, after reading text as a TOML value.
Checked check_override(const ParamSpec& spec, std::string_view text);
// "a string", "an integer", "a table", ...: what a file had where something else was expected.
std::string node_type_name(const toml::node& node);

}  // namespace fsae::config::detail
