// The map store's routes (operator/API.md "Maps"): list, open, save with versions, import a
// legacy .wyp, export GeoJSON, and the preview from the car's own code. Every input is
// checked before the store is touched; a refusal changes nothing.

#include <httplib.h>

#include <memory>

#include "control/map/geojson.hpp"
#include "control/map/wyp_format.hpp"
#include "control/racing/map_line.hpp"
#include "operator/map_json.hpp"
#include "operator/operator_server.hpp"

namespace fsae::op {
namespace {

constexpr const char* kNamePattern = "([A-Za-z0-9_-]{1,64})";

// Opens NAME from the store into `m`, or answers 404/409 and returns false.
bool open_map(Context& ctx, const std::string& name, msg::Map& m, httplib::Response& res) {
  if (!ctx.store.exists(name)) {
    send_error(res, 404, "name: no map '" + name + "' in the store");
    return false;
  }
  if (const auto s = ctx.store.load_blocking(name, m); !s.ok()) {
    send_error(res, 409, s.error);
    return false;
  }
  return true;
}

// A map body as the store keeps it: valid by map_build's checks and with a datum (the .wyp
// file holds latitude and longitude).
bool map_body(const nlohmann::json& body, msg::Map& m, httplib::Response& res) {
  if (const auto s = map_from_json(body, m); !s.ok()) {
    send_error(res, 400, s.error);
    return false;
  }
  if (!m.has_datum) {
    send_error(res, 400, "datum: required to store a map (its file keeps latitude and longitude)");
    return false;
  }
  return true;
}

// The map's racing line from its road edges (none without), as the car will drive it; a road
// narrower than the car or tighter than its turning circle answers 400 naming the waypoint. A
// waypoint without edges among edged ones (a recording whose lidar missed an edge) is saved as
// the centre-line map it still is, the reason in `note` for the reply.
bool with_racing_line(const Context& ctx, msg::Map& m, httplib::Response& res, std::string& note) {
  const auto r = control::racing::set_racing_line(m, ctx.preview.car, ctx.preview.racing);
  if (r.edges_incomplete) {
    note = "no racing line: " + r.error;
    return true;
  }
  if (!r.ok()) send_error(res, 400, r.error);
  return r.ok();
}

}  // namespace

void install_map_routes(httplib::Server& svr, Context& ctx) {
  svr.Get("/api/maps", [&ctx](const httplib::Request&, httplib::Response& res) {
    nlohmann::ordered_json out = nlohmann::ordered_json::array();
    for (const MapEntry& e : ctx.store.list_blocking()) {
      out.push_back({{"name", e.name},
                     {"waypoints", e.waypoints},
                     {"closed", e.closed},
                     {"modified_s", e.modified_s},
                     {"versions", e.versions}});
    }
    send_json(res, 200, out);
  });
  svr.Get(std::string("/api/maps/") + kNamePattern,
          [&ctx](const httplib::Request& req, httplib::Response& res) {
            auto m = std::make_unique<msg::Map>();
            if (!open_map(ctx, req.matches[1], *m, res)) return;
            send_json(res, 200, map_to_json(req.matches[1], *m));
          });
  svr.Get(std::string("/api/maps/") + kNamePattern + "/geojson",
          [&ctx](const httplib::Request& req, httplib::Response& res) {
            auto m = std::make_unique<msg::Map>();
            if (!open_map(ctx, req.matches[1], *m, res)) return;
            std::string text;
            if (const auto s = control::map::format_geojson(*m, text); !s.ok()) {
              return send_error(res, 409, s.error);
            }
            res.set_content(text, "application/geo+json");
          });
  svr.Put(std::string("/api/maps/") + kNamePattern,
          [&ctx](const httplib::Request& req, httplib::Response& res) {
            const std::string name = req.matches[1];
            nlohmann::json body;
            if (!parse_json_body(req, res, body)) return;
            if (body.contains("name") && body["name"] != name) {
              return send_error(res, 400, "name: the body's name differs from the path's");
            }
            auto m = std::make_unique<msg::Map>();
            std::string note;
            if (!map_body(body, *m, res) || !with_racing_line(ctx, *m, res, note)) return;
            std::size_t versions = 0;
            if (const auto s = ctx.store.save_blocking(name, *m, versions); !s.ok()) {
              return send_error(res, 409, s.error);
            }
            nlohmann::ordered_json reply = {{"name", name}, {"versions", versions}};
            if (!note.empty()) reply["racing_line_note"] = note;
            send_json(res, 200, reply);
          });
  svr.Post("/api/maps/import", [&ctx](const httplib::Request& req, httplib::Response& res) {
    nlohmann::json body;
    if (!parse_json_body(req, res, body)) return;
    const auto name = body.find("name");
    if (name == body.end() || !name->is_string() || !valid_map_name(name->get<std::string>())) {
      return send_error(res, 400, "name: expected 1..64 of A-Z a-z 0-9 _ -");
    }
    const auto wyp = body.find("wyp");
    if (wyp == body.end() || !wyp->is_string()) {
      return send_error(res, 400, "wyp: expected the .wyp file's text");
    }
    auto m = std::make_unique<msg::Map>();
    const std::string text = wyp->get<std::string>();
    if (const auto s = control::map::parse_wyp(text, "wyp", *m); !s.ok()) {
      return send_error(res, 400, s.error);
    }
    std::string note;
    if (!with_racing_line(ctx, *m, res, note)) return;
    std::size_t versions = 0;
    if (const auto s = ctx.store.save_blocking(*name, *m, versions); !s.ok()) {
      return send_error(res, 409, s.error);
    }
    nlohmann::ordered_json reply = map_to_json(*name, *m);
    if (!note.empty()) reply["racing_line_note"] = note;
    send_json(res, 200, reply);
  });
  svr.Post("/api/maps/preview", [&ctx](const httplib::Request& req, httplib::Response& res) {
    nlohmann::json body;
    if (!parse_json_body(req, res, body)) return;
    auto m = std::make_unique<msg::Map>();
    // A map being edited may be invalid: its errors are the answer, not a refusal.
    if (const auto s = map_from_json(body, *m); !s.ok()) {
      return send_json(res, 200,
                       {{"errors", {s.error}},
                        {"spline", nlohmann::ordered_json::array()},
                        {"infeasible", nlohmann::ordered_json::array()},
                        {"lap_s", 0.0},
                        {"racing_line", nlohmann::ordered_json::array()},
                        {"racing_line_lap_s", 0.0}});
    }
    send_json(res, 200, preview_map(*m, ctx.preview));
  });
}

}  // namespace fsae::op
