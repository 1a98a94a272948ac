// Internal to fsae_config: how values, ranges and types are spelled in messages and printouts.
#pragma once

#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include "config/params.hpp"

namespace fsae::config::detail {

// Shortest text that reads back to the same double ("0.1", "1e-300", "1000").
std::string human_real(double value);
// human_real made a TOML float literal ("1000.0"), so a printed real stays a real.
std::string toml_real(double value);
// A TOML basic string with quotes and escapes.
std::string toml_string(std::string_view text);
// A value as a TOML literal: how printouts and ParamInfo show it.
std::string toml_literal(const Value& value);

std::string kind_name(Kind kind);               // "real", "integer", "flag", "text"
std::string expected_name(Kind kind);           // "a number", "an integer", ...
std::string range_text(const ParamSpec& spec);  // "[1, 10000]", "one of {a, b}", "any string"
// " Hz" for a param with a unit, "" without: appended to a range in messages.
std::string unit_suffix(const ParamSpec& spec);

// Appends the parts. `"[" + std::string(...)` trips a false -Wrestrict in GCC 12 (PR105651);
// this sidesteps it.
std::string concat(std::initializer_list<std::string_view> parts);
std::string join(const std::vector<std::string>& items, std::string_view separator);

}  // namespace fsae::config::detail
