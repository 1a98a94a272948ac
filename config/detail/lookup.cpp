#include "config/detail/lookup.hpp"

#include "config/detail/text.hpp"

namespace fsae::config::detail {

std::optional<size_t> find_binding(const Bindings& bindings, const std::string& table) {
  for (size_t i = 0; i < bindings.size(); ++i) {
    if (bindings[i]->table() == table) {
      return i;
    }
  }
  return std::nullopt;
}

std::optional<size_t> find_param(const Binding& binding, const std::string& key) {
  for (size_t i = 0; i < binding.size(); ++i) {
    if (binding.spec(i).key == key) {
      return i;
    }
  }
  return std::nullopt;
}

bool is_parent_table(const Bindings& bindings, const std::string& table) {
  const std::string prefix = table + ".";
  for (const auto& binding : bindings) {
    if (binding->table().starts_with(prefix)) {
      return true;
    }
  }
  return false;
}

bool key_names_table(const Binding& binding, const std::string& table) {
  const std::string prefix = binding.table() + ".";
  return table.starts_with(prefix) && find_param(binding, table.substr(prefix.size())).has_value();
}

std::string unknown_key_message(const Bindings& bindings, const std::string& path,
                                const std::string& dotted, bool is_table) {
  const std::string head =
      std::string("unknown ") + (is_table ? "table" : "key") + " '" + dotted + "'";
  if (const auto owner = find_binding(bindings, path)) {
    const Binding& binding = *bindings[*owner];
    std::vector<std::string> keys;
    for (size_t i = 0; i < binding.size(); ++i) {
      keys.push_back(binding.spec(i).key);
    }
    return head + " (known keys in [" + path + "]: " + (keys.empty() ? "none" : join(keys, ", ")) +
           ")";
  }
  // Under a parent such as [drivers], its children are the useful hint; elsewhere, all tables.
  std::vector<std::string> tables;
  for (const auto& binding : bindings) {
    if (!path.empty() && binding->table().starts_with(path + ".")) {
      tables.push_back("[" + binding->table() + "]");
    }
  }
  if (tables.empty()) {
    for (const auto& binding : bindings) {
      tables.push_back("[" + binding->table() + "]");
    }
  }
  return head + " (known tables: " + (tables.empty() ? "none" : join(tables, ", ")) + ")";
}

}  // namespace fsae::config::detail
