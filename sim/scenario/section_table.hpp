#pragma once
// Applies one TOML table of a scenario file to a declared config::Section, so scenario keys get
// the same declared ranges, types and error texts as config files ("file:line: key 'x.y': ...").
// Unknown keys are errors. Host-side only (allocates, throws ScenarioError).

#include <toml++/toml.h>

#include <algorithm>
#include <stdexcept>
#include <string>

#include "config/params.hpp"

namespace fsae::sim {

struct ScenarioError : std::runtime_error {
  ScenarioError(const std::string& file, int line, const std::string& key, const std::string& what)
      : std::runtime_error(file + ":" + std::to_string(line) + ": " +
                           (key.empty() ? std::string() : "key '" + key + "': ") + what),
        source(file),
        line_number(line),
        dotted_key(key) {}
  std::string source;
  int line_number;
  std::string dotted_key;
};

inline int line_of(const toml::node& node) {
  return static_cast<int>(node.source().begin.line);
}

namespace detail {
// Checks one value against its spec; returns an error text or "" and fills value.
std::string check_value(const config::ParamSpec& spec, const toml::node& node,
                        config::Value& value);
}  // namespace detail

// Every key of `table` must name a parameter of `section`; `prefix` is the table's dotted name
// in the file (for messages). Keys listed in `skip` are left for the caller.
template <class Cfg>
void apply_table(const config::Section<Cfg>& section, const toml::table& table, Cfg& target,
                 const std::string& file, const std::string& prefix,
                 std::initializer_list<std::string_view> skip = {}) {
  for (const auto& [k, node] : table) {
    const std::string key(k.str());
    if (std::find(skip.begin(), skip.end(), key) != skip.end()) continue;
    const std::string dotted = prefix + "." + key;
    const auto* param = [&]() -> const config::Param<Cfg>* {
      for (const auto& p : section.params()) {
        if (p.spec().key == key) return &p;
      }
      return nullptr;
    }();
    if (param == nullptr) throw ScenarioError(file, line_of(node), dotted, "unknown key");
    config::Value value;
    const std::string error = detail::check_value(param->spec(), node, value);
    if (!error.empty()) throw ScenarioError(file, line_of(node), dotted, error);
    param->store(target, value);
  }
}

}  // namespace fsae::sim
