#include "control/map/geojson.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "control/map/geo.hpp"
#include "control/map/map_build.hpp"

namespace fsae::control::map {

namespace {

using nlohmann::json;

json position(const GeoPoint& g) {
  return json::array({g.lon_deg, g.lat_deg});
}

json point_feature(const GeoPoint& g, json properties) {
  return {{"type", "Feature"},
          {"geometry", {{"type", "Point"}, {"coordinates", position(g)}}},
          {"properties", std::move(properties)}};
}

// Line and column of a byte offset, for JSON syntax errors.
std::string location(std::string_view text, std::size_t byte) {
  std::size_t line = 1;
  std::size_t col = 1;
  for (std::size_t i = 0; i < byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
  }
  return std::to_string(line) + ":" + std::to_string(col);
}

std::optional<GeoPoint> read_position(const json& c) {
  if (!c.is_array() || c.size() < 2 || c.size() > 3 || !c[0].is_number() || !c[1].is_number()) {
    return std::nullopt;
  }
  const GeoPoint g{c[1].get<double>(), c[0].get<double>()};
  if (!valid_geo(g)) return std::nullopt;
  return g;
}

struct PendingPoint {
  PointKind kind;
  GeoPoint at;
  double speed_limit_mps;
  std::size_t feature;
  double left_edge_m = 0.0;
  double right_edge_m = 0.0;
};

json line_feature(const json& coordinates, const char* kind) {
  return {{"type", "Feature"},
          {"geometry", {{"type", "LineString"}, {"coordinates", coordinates}}},
          {"properties", {{"kind", kind}}}};
}

// The positions of LineString feature `index`, appended as `kind` points.
std::string line_points(const json& features, std::size_t index, PointKind kind,
                        std::vector<PendingPoint>& points) {
  // const operator[] on a missing key is undefined behaviour in nlohmann: look first.
  const json& geom = features[index]["geometry"];
  if (!geom.contains("coordinates") || !geom["coordinates"].is_array()) {
    return "feature " + std::to_string(index) + ": LineString without coordinates";
  }
  for (const auto& c : geom["coordinates"]) {
    const auto at = read_position(c);
    if (!at) {
      return "feature " + std::to_string(index) +
             ": a position is not [longitude, latitude] in range";
    }
    points.push_back({kind, *at, 0.0, index});
  }
  return {};
}

}  // namespace

Status format_geojson(const Map& m, std::string& out) {
  if (!m.has_datum) return Status::failure("map has no datum");
  const LocalFrame frame(m.datum);
  json features = json::array();
  features.push_back(point_feature({m.datum.lat_deg, m.datum.lon_deg},
                                   {{"kind", "datum"}, {"altitude_m", m.datum.alt_m}}));
  json line = json::array();
  for (std::size_t i = 0; i < m.waypoint_count; ++i) {
    const GeoPoint g = frame.to_geo(m.waypoints[i].pos);
    json props = {{"kind", "waypoint"}, {"index", i}};
    if (m.waypoints[i].speed_limit_mps > 0.0) {
      props["speed_limit_mps"] = m.waypoints[i].speed_limit_mps;
    }
    if (m.waypoints[i].left_edge_m > 0.0 || m.waypoints[i].right_edge_m > 0.0) {
      props["left_edge_m"] = m.waypoints[i].left_edge_m;
      props["right_edge_m"] = m.waypoints[i].right_edge_m;
    }
    features.push_back(point_feature(g, std::move(props)));
    line.push_back(position(g));
  }
  if (m.closed && m.waypoint_count > 0) line.push_back(line.front());
  if (line.size() >= 2) features.push_back(line_feature(line, "route"));
  json racing = json::array();
  for (const auto& p : m.racing_line()) racing.push_back(position(frame.to_geo(p)));
  // The line's points in order: a closed map's line closes back to its first point.
  if (!racing.empty()) features.push_back(line_feature(racing, "racing_line"));
  for (const auto& p : m.fences()) {
    features.push_back(point_feature(frame.to_geo(p), {{"kind", "fence_post"}}));
  }
  for (const auto& p : m.detected()) {
    features.push_back(point_feature(frame.to_geo(p), {{"kind", "detected_post"}}));
  }
  const json doc = {{"type", "FeatureCollection"},
                    {"properties", {{"format", "fsae-auto map"}, {"closed", m.closed}}},
                    {"features", std::move(features)}};
  out = doc.dump(1);
  out.push_back('\n');
  return Status::success();
}

namespace {
Status interpret(const nlohmann::json& doc, const std::string& src, Map& out);
}  // namespace

Status parse_geojson(std::string_view text, std::string_view source, Map& out) {
  const std::string src(source);
  auto fail = [&](const std::string& what) { return Status::failure(src + ": " + what); };
  json doc;
  try {
    doc = json::parse(text.begin(), text.end());
  } catch (const json::parse_error& e) {
    return Status::failure(src + ":" + location(text, e.byte == 0 ? 0 : e.byte - 1) + ": " +
                           e.what());
  } catch (const json::exception& e) {
    // e.g. out_of_range for a number that overflows a double (found by the mutation test).
    return fail(e.what());
  }
  try {
    return interpret(doc, src, out);
  } catch (const json::exception& e) {
    return fail(e.what());
  }
}

namespace {

Status interpret(const json& doc, const std::string& src, Map& out) {
  auto fail = [&](const std::string& what) { return Status::failure(src + ": " + what); };
  if (!doc.is_object() || doc.value("type", "") != "FeatureCollection" ||
      !doc.contains("features") || !doc["features"].is_array()) {
    return fail("not a GeoJSON FeatureCollection with a 'features' array");
  }
  clear(out);
  std::optional<Datum> datum;
  std::vector<PendingPoint> points;
  std::optional<std::size_t> route_line;
  std::optional<std::size_t> racing_line;
  const json& features = doc["features"];
  for (std::size_t i = 0; i < features.size(); ++i) {
    const json& f = features[i];
    auto ffail = [&](const std::string& what) {
      return fail("feature " + std::to_string(i) + ": " + what);
    };
    if (!f.is_object() || !f.contains("geometry") || !f["geometry"].is_object()) {
      return ffail("not a Feature with a geometry");
    }
    const json& geom = f["geometry"];
    const json props =
        f.contains("properties") && f["properties"].is_object() ? f["properties"] : json::object();
    const std::string type = geom.value("type", "");
    const std::string kind =
        props.contains("kind") && props["kind"].is_string() ? props["kind"].get<std::string>() : "";
    if (type == "LineString") {
      if (!route_line && (kind.empty() || kind == "route")) route_line = i;
      if (kind == "racing_line") {
        if (racing_line) return ffail("second racing_line");
        racing_line = i;
      }
      continue;
    }
    if (type != "Point") continue;  // polygons and others belong to other tools
    const auto at =
        geom.contains("coordinates") ? read_position(geom["coordinates"]) : std::nullopt;
    if (!at) return ffail("coordinates are not [longitude, latitude] in range");
    if (kind == "datum") {
      if (datum) return ffail("second datum");
      const json alt = props.value("altitude_m", json(0.0));
      if (!alt.is_number()) return ffail("altitude_m is not a number");
      datum = Datum{at->lat_deg, at->lon_deg, alt.get<double>()};
      if (Status s = check_datum(*datum); !s.ok()) return ffail(s.error);
    } else if (kind == "waypoint" || kind.empty()) {
      const json v = props.value("speed_limit_mps", json(0.0));
      if (!v.is_number()) return ffail("speed_limit_mps is not a number");
      const json left = props.value("left_edge_m", json(0.0));
      const json right = props.value("right_edge_m", json(0.0));
      if (!left.is_number() || !right.is_number()) {
        return ffail("left_edge_m or right_edge_m is not a number");
      }
      points.push_back(
          {PointKind::waypoint, *at, v.get<double>(), i, left.get<double>(), right.get<double>()});
    } else if (kind == "fence_post") {
      points.push_back({PointKind::fence_post, *at, 0.0, i});
    } else if (kind == "detected_post") {
      points.push_back({PointKind::detected_post, *at, 0.0, i});
    } else if (kind != "route") {
      return ffail("unknown kind '" + kind + "' (datum, waypoint, fence_post, detected_post)");
    }
  }
  const bool has_waypoints = std::any_of(
      points.begin(), points.end(), [](const auto& p) { return p.kind == PointKind::waypoint; });
  if (!has_waypoints && route_line) {
    const std::string e = line_points(features, *route_line, PointKind::waypoint, points);
    if (!e.empty()) return fail(e);
  }
  if (racing_line) {
    const std::string e = line_points(features, *racing_line, PointKind::racing_line_point, points);
    if (!e.empty()) return fail(e);
  }
  if (!datum) {
    const auto first = std::find_if(points.begin(), points.end(),
                                    [](const auto& p) { return p.kind == PointKind::waypoint; });
    if (first == points.end()) return fail("no datum feature and no waypoint to take it from");
    datum = Datum{first->at.lat_deg, first->at.lon_deg, 0.0};
  }
  out.datum = *datum;
  out.has_datum = true;
  if (doc.contains("properties") && doc["properties"].is_object()) {
    const json closed = doc["properties"].value("closed", json(false));
    if (!closed.is_boolean()) return fail("'closed' is not true or false");
    out.closed = closed.get<bool>();
  }
  const LocalFrame frame(out.datum);
  for (const auto& p : points) {
    const EnuPoint e = frame.to_enu(p.at);
    const bool waypoint = p.kind == PointKind::waypoint;
    Status s = waypoint ? append_waypoint(out, e, p.speed_limit_mps) : append_point(out, p.kind, e);
    if (s.ok() && waypoint) {
      s = set_waypoint_edges(out, out.waypoint_count - 1, p.left_edge_m, p.right_edge_m);
    }
    if (!s.ok()) {
      return fail("feature " + std::to_string(p.feature) + ": " + point_kind_name(p.kind) + ": " +
                  s.error);
    }
  }
  return Status::success();
}

}  // namespace

}  // namespace fsae::control::map
