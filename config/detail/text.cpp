#include "config/detail/text.hpp"

#include <charconv>
#include <system_error>

namespace fsae::config::detail {

std::string human_real(double value) {
  char buf[64];
  const auto result = std::to_chars(buf, buf + sizeof buf, value);
  return std::string(buf, result.ptr);
}

std::string toml_real(double value) {
  std::string out = human_real(value);
  // "1000" or "-3" would read back as a TOML integer; "1e+20", "inf" and "nan" are floats already.
  if (out.find_first_not_of("-0123456789") == std::string::npos) {
    out += ".0";
  }
  return out;
}

std::string toml_string(std::string_view text) {
  std::string out = "\"";
  for (const char c : text) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\b':
        out += "\\b";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\f':
        out += "\\f";
        break;
      case '\r':
        out += "\\r";
        break;
      default: {
        const auto byte = static_cast<unsigned char>(c);
        // TOML forbids raw control characters in basic strings.
        if (byte < 0x20 || byte == 0x7f) {
          constexpr char hex[] = "0123456789abcdef";
          out += "\\u00";
          out += hex[byte >> 4];
          out += hex[byte & 0xf];
        } else {
          out += c;
        }
      }
    }
  }
  out += '"';
  return out;
}

std::string toml_literal(const Value& value) {
  switch (static_cast<Kind>(value.index())) {
    case Kind::real:
      return toml_real(std::get<double>(value));
    case Kind::integer:
      return std::to_string(std::get<int64_t>(value));
    case Kind::flag:
      return std::get<bool>(value) ? "true" : "false";
    case Kind::text:
      return toml_string(std::get<std::string>(value));
  }
  return {};
}

std::string kind_name(Kind kind) {
  switch (kind) {
    case Kind::real:
      return "real";
    case Kind::integer:
      return "integer";
    case Kind::flag:
      return "flag";
    case Kind::text:
      return "text";
  }
  return {};
}

std::string expected_name(Kind kind) {
  switch (kind) {
    case Kind::real:
      return "a number";
    case Kind::integer:
      return "an integer";
    case Kind::flag:
      return "a boolean";
    case Kind::text:
      return "a string";
  }
  return {};
}

std::string range_text(const ParamSpec& spec) {
  switch (spec.kind) {
    case Kind::real:
      return concat({"[", human_real(spec.real_min), ", ", human_real(spec.real_max), "]"});
    case Kind::integer:
      return concat({"[", std::to_string(spec.int_min), ", ", std::to_string(spec.int_max), "]"});
    case Kind::flag:
      return "true or false";
    case Kind::text:
      return spec.allowed.empty() ? "any string" : "one of {" + join(spec.allowed, ", ") + "}";
  }
  return {};
}

std::string unit_suffix(const ParamSpec& spec) {
  return spec.unit.empty() ? std::string() : " " + spec.unit;
}

std::string concat(std::initializer_list<std::string_view> parts) {
  std::string out;
  for (const auto part : parts) {
    out.append(part);
  }
  return out;
}

std::string join(const std::vector<std::string>& items, std::string_view separator) {
  std::string out;
  for (size_t i = 0; i < items.size(); ++i) {
    if (i > 0) {
      out += separator;
    }
    out += items[i];
  }
  return out;
}

}  // namespace fsae::config::detail
