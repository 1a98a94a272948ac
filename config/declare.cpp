// Checks on declarations: a bad declaration is a programming error, found at startup.
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "config/detail/text.hpp"
#include "config/params.hpp"

namespace fsae::config {

ConfigError::ConfigError(const std::string& message, std::string source_name, int line_number,
                         std::string dotted_key, int column_number)
    : std::runtime_error(message),
      source(std::move(source_name)),
      line(line_number),
      key(std::move(dotted_key)),
      column(column_number) {}

namespace detail {
namespace {

// Bare TOML keys only, so the printout needs no quoting and dotted names are unambiguous.
bool is_bare_key(std::string_view key) {
  return !key.empty() && std::all_of(key.begin(), key.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '-';
  });
}

// Descriptions, units and allowed words are printed inside '#' comments.
bool is_one_line(std::string_view text) {
  return text.find_first_of("\r\n") == text.npos;
}

[[noreturn]] void fail(const std::string& table, const std::string& key, const std::string& why) {
  throw std::logic_error("config declaration [" + table + "] '" + key + "': " + why);
}

void validate_real(const std::string& table, const ParamSpec& spec) {
  const double def = std::get<double>(spec.default_value);
  if (!std::isfinite(spec.real_min) || !std::isfinite(spec.real_max) || !std::isfinite(def)) {
    fail(table, spec.key, "min, max and default must be finite");
  }
  if (spec.real_min > spec.real_max) {
    fail(table, spec.key, "min is greater than max in " + range_text(spec));
  }
  if (def < spec.real_min || def > spec.real_max) {
    fail(table, spec.key, "default " + human_real(def) + " is outside " + range_text(spec));
  }
}

void validate_integer(const std::string& table, const ParamSpec& spec) {
  const int64_t def = std::get<int64_t>(spec.default_value);
  if (spec.int_min > spec.int_max) {
    fail(table, spec.key, "min is greater than max in " + range_text(spec));
  }
  if (def < spec.int_min || def > spec.int_max) {
    fail(table, spec.key, "default " + std::to_string(def) + " is outside " + range_text(spec));
  }
  if (spec.int_field && (spec.int_min < std::numeric_limits<int>::min() ||
                         spec.int_max > std::numeric_limits<int>::max())) {
    fail(table, spec.key, "range " + range_text(spec) + " does not fit an int field");
  }
}

void validate_text(const std::string& table, const ParamSpec& spec) {
  const auto& allowed = spec.allowed;
  for (size_t i = 0; i < allowed.size(); ++i) {
    if (!is_one_line(allowed[i])) {
      fail(table, spec.key, "allowed values must be one line");
    }
    if (std::find(allowed.begin() + static_cast<std::ptrdiff_t>(i) + 1, allowed.end(),
                  allowed[i]) != allowed.end()) {
      fail(table, spec.key, "allowed value '" + allowed[i] + "' is listed twice");
    }
  }
  const auto& def = std::get<std::string>(spec.default_value);
  if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), def) == allowed.end()) {
    fail(table, spec.key, "default '" + def + "' is not " + range_text(spec));
  }
}

void validate_param(const std::string& table, const DeclaredParam& param) {
  const ParamSpec& spec = *param.spec;
  if (!is_bare_key(spec.key)) {
    fail(table, spec.key, "key must be non-empty and use only A-Z a-z 0-9 _ -");
  }
  if (param.field_is_null) {
    fail(table, spec.key, "field pointer is null");
  }
  if (param.field_kind != spec.kind ||
      spec.default_value.index() != static_cast<size_t>(spec.kind)) {
    fail(table, spec.key, "field, default and kind disagree (build params with real/integer/...)");
  }
  if (spec.description.empty() || !is_one_line(spec.description)) {
    fail(table, spec.key, "description must be one non-empty line");
  }
  if (!is_one_line(spec.unit)) {
    fail(table, spec.key, "unit must be one line");
  }
  switch (spec.kind) {
    case Kind::real:
      validate_real(table, spec);
      break;
    case Kind::integer:
      validate_integer(table, spec);
      break;
    case Kind::flag:
      break;
    case Kind::text:
      validate_text(table, spec);
      break;
  }
}

}  // namespace

void validate_section(const std::string& table, const std::vector<DeclaredParam>& params) {
  size_t start = 0;
  while (true) {
    const size_t dot = table.find('.', start);
    const std::string_view part = std::string_view(table).substr(start, dot - start);
    if (!is_bare_key(part)) {
      throw std::logic_error("config declaration: table name '" + table +
                             "' must be dot-separated parts of A-Z a-z 0-9 _ -");
    }
    if (dot == std::string::npos) {
      break;
    }
    start = dot + 1;
  }
  for (size_t i = 0; i < params.size(); ++i) {
    validate_param(table, params[i]);
    for (size_t j = 0; j < i; ++j) {
      if (params[j].spec->key == params[i].spec->key) {
        fail(table, params[i].spec->key, "key is declared twice");
      }
    }
  }
}

void throw_duplicate_field(const std::string& table, const std::string& first,
                           const std::string& second) {
  fail(table, second, "writes the same field as '" + first + "'");
}

}  // namespace detail
}  // namespace fsae::config
