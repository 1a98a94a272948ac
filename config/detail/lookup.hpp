// Internal to fsae_config: finding bound tables and keys, and naming the ones that exist.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "config/params.hpp"

namespace fsae::config::detail {

using Bindings = std::vector<std::unique_ptr<Binding>>;

std::optional<size_t> find_binding(const Bindings& bindings, const std::string& table);
std::optional<size_t> find_param(const Binding& binding, const std::string& key);
// "drivers" is a parent of a bound "drivers.gps": a file may name it without it being unknown.
bool is_parent_table(const Bindings& bindings, const std::string& table);
// True if `table` is "<binding's table>.<one of its keys>", so one name means two things.
bool key_names_table(const Binding& binding, const std::string& table);
// "unknown key 'loop.rate' (known keys in [loop]: rate_hz, priority)" and the like.
std::string unknown_key_message(const Bindings& bindings, const std::string& path,
                                const std::string& dotted, bool is_table);

}  // namespace fsae::config::detail
