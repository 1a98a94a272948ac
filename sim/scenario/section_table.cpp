#include "sim/scenario/section_table.hpp"

#include <cmath>
#include <sstream>

namespace fsae::sim::detail {
namespace {

std::string number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// Built by appending: g++ 12 -O3 raises a false -Wrestrict on chained operator+ of strings.
std::string range_text(const config::ParamSpec& spec) {
  std::string r = "[";
  if (spec.kind == config::Kind::integer) {
    r += std::to_string(spec.int_min);
    r += ", ";
    r += std::to_string(spec.int_max);
  } else {
    r += number(spec.real_min);
    r += ", ";
    r += number(spec.real_max);
  }
  r += "]";
  if (!spec.unit.empty()) {
    r += " ";
    r += spec.unit;
  }
  return r;
}

std::string out_of_range(const std::string& value, const config::ParamSpec& spec) {
  std::string r = value;
  r += " is out of range ";
  r += range_text(spec);
  return r;
}

}  // namespace

std::string check_value(const config::ParamSpec& spec, const toml::node& node,
                        config::Value& value) {
  switch (spec.kind) {
    case config::Kind::real: {
      double v = 0;
      if (const auto* f = node.as_floating_point()) {
        v = f->get();
      } else if (const auto* i = node.as_integer()) {
        v = static_cast<double>(i->get());
      } else {
        return "expected a number";
      }
      if (!std::isfinite(v)) return "expected a finite number";
      if (v < spec.real_min || v > spec.real_max) {
        return out_of_range(number(v), spec);
      }
      value = v;
      return "";
    }
    case config::Kind::integer: {
      const auto* i = node.as_integer();
      if (i == nullptr) return "expected an integer";
      if (i->get() < spec.int_min || i->get() > spec.int_max) {
        return out_of_range(std::to_string(i->get()), spec);
      }
      value = static_cast<int64_t>(i->get());
      return "";
    }
    case config::Kind::flag: {
      const auto* b = node.as_boolean();
      if (b == nullptr) return "expected true or false";
      value = b->get();
      return "";
    }
    case config::Kind::text: {
      const auto* s = node.as_string();
      if (s == nullptr) return "expected a string";
      if (!spec.allowed.empty() &&
          std::find(spec.allowed.begin(), spec.allowed.end(), s->get()) == spec.allowed.end()) {
        std::string r = "\"";
        r += s->get();
        r += "\" is not one of ";
        for (std::size_t k = 0; k < spec.allowed.size(); ++k) {
          if (k > 0) r += ", ";
          r += "\"";
          r += spec.allowed[k];
          r += "\"";
        }
        return r;
      }
      value = s->get();
      return "";
    }
  }
  return "unsupported kind";
}

}  // namespace fsae::sim::detail
