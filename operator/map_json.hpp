#pragma once
// The Map JSON of operator/API.md, read and written. Reading checks every field through the
// same checks as the file readers (control/map/map_build.hpp) and names the field that is
// wrong ("waypoints[3].east_m: expected a number"); on error `out` is unspecified. Pure.

#include <nlohmann/json.hpp>
#include <string>

#include "control/map/map_types.hpp"

namespace fsae::op {

[[nodiscard]] nlohmann::ordered_json map_to_json(const std::string& name, const msg::Map& m);
[[nodiscard]] control::map::Status map_from_json(const nlohmann::json& j, msg::Map& out);

// A map name: 1..64 of [A-Za-z0-9_-], so it is a file name in the store and nothing more.
[[nodiscard]] bool valid_map_name(const std::string& name);

// The JSON fields a request must have: "FIELD: expected a number" style errors.
[[nodiscard]] control::map::Status require_number(const nlohmann::json& j, const char* field,
                                                  double lo, double hi, double& out);

}  // namespace fsae::op
