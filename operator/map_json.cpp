#include "operator/map_json.hpp"

#include <cmath>

#include "control/map/map_build.hpp"

namespace fsae::op {
namespace {

namespace cm = control::map;
using cm::Status;

Status number_at(const nlohmann::json& obj, const std::string& where, const char* key,
                 double& out) {
  if (!obj.is_object()) return Status::failure(where + ": expected an object");
  const auto it = obj.find(key);
  if (it == obj.end()) return Status::failure(where + "." + key + ": missing");
  if (!it->is_number()) return Status::failure(where + "." + key + ": expected a number");
  out = it->get<double>();
  if (!std::isfinite(out)) return Status::failure(where + "." + key + ": not finite");
  return Status::success();
}

Status points(const nlohmann::json& j, const char* key, cm::PointKind kind, msg::Map& out) {
  const auto it = j.find(key);
  if (it == j.end()) return Status::success();  // optional: none
  if (!it->is_array()) return Status::failure(std::string(key) + ": expected an array");
  for (std::size_t i = 0; i < it->size(); ++i) {
    const std::string where = std::string(key) + "[" + std::to_string(i) + "]";
    cm::EnuPoint p;
    if (Status s = number_at((*it)[i], where, "east_m", p.east_m); !s.ok()) return s;
    if (Status s = number_at((*it)[i], where, "north_m", p.north_m); !s.ok()) return s;
    if (kind == cm::PointKind::waypoint) {
      double limit = 0;
      if ((*it)[i].contains("speed_limit_mps")) {
        if (Status s = number_at((*it)[i], where, "speed_limit_mps", limit); !s.ok()) return s;
      }
      if (Status s = cm::append_waypoint(out, p, limit); !s.ok()) {
        return Status::failure(where + ": " + s.error);
      }
      // The road edges are optional (each 0 = unknown).
      double edge[2] = {0, 0};
      const char* const edge_keys[2] = {"left_edge_m", "right_edge_m"};
      for (int k = 0; k < 2; ++k) {
        if (!(*it)[i].contains(edge_keys[k])) continue;
        if (Status s = number_at((*it)[i], where, edge_keys[k], edge[k]); !s.ok()) return s;
      }
      if (Status s = cm::set_waypoint_edges(out, out.waypoint_count - 1, edge[0], edge[1]);
          !s.ok()) {
        return Status::failure(where + ": " + s.error);
      }
    } else if (Status s = cm::append_point(out, kind, p); !s.ok()) {
      return Status::failure(where + ": " + s.error);
    }
  }
  return Status::success();
}

nlohmann::ordered_json enu_list(std::span<const msg::EnuPoint> ps) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (const auto& p : ps) a.push_back({{"east_m", p.east_m}, {"north_m", p.north_m}});
  return a;
}

}  // namespace

nlohmann::ordered_json map_to_json(const std::string& name, const msg::Map& m) {
  nlohmann::ordered_json wps = nlohmann::ordered_json::array();
  for (const auto& w : m.route()) {
    wps.push_back({{"east_m", w.pos.east_m},
                   {"north_m", w.pos.north_m},
                   {"speed_limit_mps", w.speed_limit_mps},
                   {"left_edge_m", w.left_edge_m},
                   {"right_edge_m", w.right_edge_m}});
  }
  nlohmann::ordered_json datum = nullptr;
  if (m.has_datum) {
    datum = {{"lat_deg", m.datum.lat_deg}, {"lon_deg", m.datum.lon_deg}, {"alt_m", m.datum.alt_m}};
  }
  return {{"name", name},
          {"closed", m.closed},
          {"datum", datum},
          {"waypoints", wps},
          {"fence_posts", enu_list(m.fences())},
          {"detected_posts", enu_list(m.detected())},
          {"racing_line", enu_list(m.racing_line())}};
}

Status map_from_json(const nlohmann::json& j, msg::Map& out) {
  msg::clear(out);
  if (!j.is_object()) return Status::failure("map: expected a JSON object");
  // racing_line is read-only: computed from the edges on save (server_maps.cpp), ignored here.
  static const char* const kKnown[] = {"name",        "closed",         "datum",      "waypoints",
                                       "fence_posts", "detected_posts", "racing_line"};
  for (const auto& [key, value] : j.items()) {
    if (std::find(std::begin(kKnown), std::end(kKnown), key) == std::end(kKnown)) {
      return Status::failure(key + ": unknown field");
    }
  }
  if (const auto it = j.find("closed"); it != j.end()) {
    if (!it->is_boolean()) return Status::failure("closed: expected true or false");
    out.closed = it->get<bool>();
  }
  if (const auto it = j.find("datum"); it != j.end() && !it->is_null()) {
    msg::Datum d;
    if (Status s = number_at(*it, "datum", "lat_deg", d.lat_deg); !s.ok()) return s;
    if (Status s = number_at(*it, "datum", "lon_deg", d.lon_deg); !s.ok()) return s;
    if (it->contains("alt_m")) {
      if (Status s = number_at(*it, "datum", "alt_m", d.alt_m); !s.ok()) return s;
    }
    if (Status s = cm::check_datum(d); !s.ok()) return Status::failure("datum: " + s.error);
    out.datum = d;
    out.has_datum = true;
  }
  if (Status s = points(j, "waypoints", cm::PointKind::waypoint, out); !s.ok()) return s;
  if (Status s = points(j, "fence_posts", cm::PointKind::fence_post, out); !s.ok()) return s;
  return points(j, "detected_posts", cm::PointKind::detected_post, out);
}

bool valid_map_name(const std::string& name) {
  if (name.empty() || name.size() > 64) return false;
  for (const char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '-';
    if (!ok) return false;
  }
  return true;
}

Status require_number(const nlohmann::json& j, const char* field, double lo, double hi,
                      double& out) {
  if (!j.is_object()) return Status::failure("body: expected a JSON object");
  const auto it = j.find(field);
  if (it == j.end()) return Status::failure(std::string(field) + ": missing");
  if (!it->is_number()) return Status::failure(std::string(field) + ": expected a number");
  out = it->get<double>();
  if (!(out >= lo && out <= hi)) {
    return Status::failure(std::string(field) + ": " + std::to_string(out) + " is outside [" +
                           std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  return Status::success();
}

}  // namespace fsae::op
