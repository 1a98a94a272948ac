#include "config/detail/check.hpp"

#include <algorithm>
#include <cmath>

#include "config/detail/text.hpp"

namespace fsae::config::detail {
namespace {

Checked reject(std::string why) {
  return Checked{std::nullopt, std::move(why)};
}
Checked accept(Value value) {
  return Checked{std::move(value), {}};
}

std::string out_of_range(const std::string& value, const ParamSpec& spec) {
  return value + " is out of range " + range_text(spec) + unit_suffix(spec);
}

Checked check_real(const ParamSpec& spec, double value) {
  if (!std::isfinite(value)) {
    return reject(human_real(value) + " is not a finite number");
  }
  if (value < spec.real_min || value > spec.real_max) {
    return reject(out_of_range(human_real(value), spec));
  }
  return accept(value);
}

Checked check_integer(const ParamSpec& spec, int64_t value) {
  if (value < spec.int_min || value > spec.int_max) {
    return reject(out_of_range(std::to_string(value), spec));
  }
  return accept(value);
}

Checked check_text(const ParamSpec& spec, std::string value) {
  const auto& allowed = spec.allowed;
  if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), value) == allowed.end()) {
    return reject("'" + value + "' is not one of: " + join(allowed, ", "));
  }
  return accept(std::move(value));
}

Checked wrong_type(const ParamSpec& spec, const toml::node& node) {
  return reject("expected " + expected_name(spec.kind) + ", got " + node_type_name(node));
}

}  // namespace

std::string node_type_name(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::table:
      return "a table";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a floating-point number";
    case toml::node_type::boolean:
      return "a boolean";
    case toml::node_type::date:
      return "a date";
    case toml::node_type::time:
      return "a time";
    case toml::node_type::date_time:
      return "a date-time";
    case toml::node_type::none:
      break;
  }
  return "nothing";
}

Checked check_node(const ParamSpec& spec, const toml::node& node) {
  switch (spec.kind) {
    case Kind::real:
      // An integer is a fine way to write a real ("rate_hz = 500"); the reverse loses digits.
      if (const auto* i = node.as_integer()) {
        return check_real(spec, static_cast<double>(i->get()));
      }
      if (const auto* f = node.as_floating_point()) {
        return check_real(spec, f->get());
      }
      return wrong_type(spec, node);
    case Kind::integer:
      if (const auto* i = node.as_integer()) {
        return check_integer(spec, i->get());
      }
      return wrong_type(spec, node);
    case Kind::flag:
      if (const auto* b = node.as_boolean()) {
        return accept(b->get());
      }
      return wrong_type(spec, node);
    case Kind::text:
      if (const auto* s = node.as_string()) {
        return check_text(spec, s->get());
      }
      return wrong_type(spec, node);
  }
  return reject("unknown parameter kind");
}

Checked check_override(const ParamSpec& spec, std::string_view text) {
  const bool quoted = !text.empty() && (text.front() == '"' || text.front() == '\'');
  // Unquoted text is taken literally so `--set log.level=debug` needs no shell-quoted quotes.
  if (spec.kind == Kind::text && !quoted) {
    return check_text(spec, std::string(text));
  }
  // Built by appending: GCC 12 misreports `"'" + std::string(...)` under -Wrestrict (PR105651).
  std::string shown(1, '\'');
  shown.append(text).push_back('\'');
  // A newline would let one override smuggle in a second key.
  if (text.find_first_of("\r\n") != text.npos) {
    return reject("expected " + expected_name(spec.kind) + ", got " + shown);
  }
  // Reusing the TOML grammar keeps "1_000", "1e3" and "true" meaning what they mean in a file.
  try {
    const std::string doc = std::string("value = ").append(text);
    const toml::table table = toml::parse(std::string_view(doc), std::string_view("override"));
    const toml::node* node = table.get("value");
    if (table.size() != 1 || node == nullptr) {
      return reject("expected " + expected_name(spec.kind) + ", got " + shown);
    }
    return check_node(spec, *node);
  } catch (const toml::parse_error&) {
    return reject("expected " + expected_name(spec.kind) + ", got " + shown);
  }
}

}  // namespace fsae::config::detail
