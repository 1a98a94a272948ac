#include "sim/scenario/scenario.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>

#include "sim/scenario/cone_lines.hpp"

namespace fsae::sim {
namespace {

constexpr double kDeg = M_PI / 180.0;

// Reads one numeric key with a range; `required` keys missing are errors at the table's line.
struct Reader {
  const std::string& file;
  const toml::table& table;
  std::string prefix;
  std::vector<std::string> used;

  const toml::node* find(const std::string& key) {
    used.push_back(key);
    return table.get(key);
  }
  [[noreturn]] void fail(const toml::node& node, const std::string& key, const std::string& what) {
    throw ScenarioError(file, line_of(node), prefix.empty() ? key : prefix + "." + key, what);
  }
  double real(const std::string& key, double lo, double hi, std::optional<double> def) {
    const toml::node* n = find(key);
    if (n == nullptr) {
      if (def) return *def;
      throw ScenarioError(file, line_of(table), prefix.empty() ? key : prefix + "." + key,
                          "missing (required)");
    }
    double v = 0;
    if (const auto* f = n->as_floating_point()) {
      v = f->get();
    } else if (const auto* i = n->as_integer()) {
      v = static_cast<double>(i->get());
    } else {
      fail(*n, key, "expected a number");
    }
    if (!std::isfinite(v) || v < lo || v > hi) {
      std::ostringstream s;
      s << v << " is out of range [" << lo << ", " << hi << "]";
      fail(*n, key, s.str());
    }
    return v;
  }
  std::int64_t integer(const std::string& key, std::int64_t lo, std::int64_t hi, std::int64_t def) {
    const toml::node* n = find(key);
    if (n == nullptr) return def;
    const auto* i = n->as_integer();
    if (i == nullptr) fail(*n, key, "expected an integer");
    if (i->get() < lo || i->get() > hi) {
      fail(*n, key,
           std::to_string(i->get()) + " is out of range [" + std::to_string(lo) + ", " +
               std::to_string(hi) + "]");
    }
    return i->get();
  }
  bool flag(const std::string& key, bool def) {
    const toml::node* n = find(key);
    if (n == nullptr) return def;
    const auto* b = n->as_boolean();
    if (b == nullptr) fail(*n, key, "expected true or false");
    return b->get();
  }
  std::string text(const std::string& key, const std::string& def) {
    const toml::node* n = find(key);
    if (n == nullptr) return def;
    const auto* s = n->as_string();
    if (s == nullptr) fail(*n, key, "expected a string");
    return s->get();
  }
  Verge verge(const std::string& key, Verge def) {
    const toml::node* n = find(key);
    if (n == nullptr) return def;
    const std::string v = n->as_string() ? n->as_string()->get() : "";
    if (v == "grass") return Verge::grass;
    if (v == "curb") return Verge::curb;
    if (v == "none") return Verge::none;
    fail(*n, key, "expected \"grass\", \"curb\" or \"none\"");
  }
  // Every key not read is unknown.
  void finish(std::initializer_list<std::string_view> also = {}) {
    for (const auto& [k, node] : table) {
      const std::string key(k.str());
      if (std::find(used.begin(), used.end(), key) != used.end()) continue;
      if (std::find(also.begin(), also.end(), key) != also.end()) continue;
      fail(node, key, "unknown key");
    }
  }
};

const toml::table& subtable(const std::string& file, const toml::table& root, const char* key,
                            bool required) {
  static const toml::table empty;
  const toml::node* n = root.get(key);
  if (n == nullptr) {
    if (required) throw ScenarioError(file, 1, key, "missing table [" + std::string(key) + "]");
    return empty;
  }
  if (!n->is_table()) throw ScenarioError(file, line_of(*n), key, "expected a table");
  return *n->as_table();
}

Track read_track(const std::string& file, const toml::table& t) {
  Reader r{file, t, "track", {}};
  const bool closed = r.flag("closed", false);
  const double width = r.real("width_m", 1, 50, 8.0);
  const Verge verge = r.verge("verge", Verge::grass);
  TrackSurface surface;
  surface.cross_fall = r.real("cross_fall_pct", 0, 10, 2.0) / 100.0;
  surface.curb_height_m = r.real("curb_height_m", 0.02, 0.5, 0.12);
  surface.grass_roughness_m = r.real("grass_roughness_m", 0, 0.3, 0.04);
  r.finish({"point", "cones"});
  const toml::node* pts = t.get("point");
  if (pts == nullptr || !pts->is_array_of_tables()) {
    throw ScenarioError(file, line_of(t), "track.point",
                        "missing: the centre line needs [[track.point]] entries");
  }
  std::vector<TrackPoint> points;
  std::size_t index = 0;
  for (const auto& node : *pts->as_array()) {
    Reader p{file, *node.as_table(), "track.point[" + std::to_string(index++) + "]", {}};
    TrackPoint tp;
    tp.east_m = p.real("east_m", -1e5, 1e5, std::nullopt);
    tp.north_m = p.real("north_m", -1e5, 1e5, std::nullopt);
    tp.left_m = p.real("left_m", 0.5, 50, width / 2);
    tp.right_m = p.real("right_m", 0.5, 50, width / 2);
    tp.verge = p.verge("verge", verge);
    p.finish();
    points.push_back(tp);
  }
  try {
    return Track(std::move(points), closed, surface);
  } catch (const std::invalid_argument& e) {
    throw ScenarioError(file, line_of(*pts), "track.point", e.what());
  }
}

}  // namespace

double yaw_from_compass_deg(double heading_deg) {
  return std::remainder((90.0 - heading_deg) * kDeg, 2 * M_PI);
}
double compass_deg_from_yaw(double yaw_rad) {
  return std::fmod(90.0 - yaw_rad / kDeg + 720.0, 360.0);
}

Scenario parse_scenario(std::string_view toml_text, const std::string& source_name,
                        const VehicleParams* vehicle_base) {
  toml::table root;
  try {
    root = toml::parse(toml_text, source_name);
  } catch (const toml::parse_error& e) {
    throw ScenarioError(source_name, static_cast<int>(e.source().begin.line), "",
                        std::string(e.description()));
  }
  const std::string& file = source_name;
  Scenario s;
  s.file = source_name;
  Reader top{file, root, "", {}};
  s.name = top.text("name", "");
  if (s.name.empty()) throw ScenarioError(file, 1, "name", "missing (required)");
  s.seed = static_cast<std::uint64_t>(top.integer("seed", 0, INT64_MAX, 1));
  s.utc_start_ns =
      top.integer("utc_start_unix_s", 315964800, 4102444800, 1780000000) * 1'000'000'000;
  top.text("description", "");
  top.finish({"datum", "start", "track", "obstacle", "gps", "imu", "lidar", "lowlevel", "vehicle"});

  Reader datum{file, subtable(file, root, "datum", true), "datum", {}};
  s.datum_lat_deg = datum.real("lat_deg", -89, 89, std::nullopt);
  s.datum_lon_deg = datum.real("lon_deg", -180, 180, std::nullopt);
  s.datum_alt_m = datum.real("alt_m", -500, 9000, 0.0);
  datum.finish();

  Reader start{file, subtable(file, root, "start", true), "start", {}};
  s.start_east_m = start.real("east_m", -1e5, 1e5, 0.0);
  s.start_north_m = start.real("north_m", -1e5, 1e5, 0.0);
  s.start_yaw_rad = yaw_from_compass_deg(start.real("heading_deg", -360, 360, 0.0));
  start.finish();

  const toml::table& track = subtable(file, root, "track", true);
  s.track = read_track(file, track);

  if (const toml::node* obs = root.get("obstacle")) {
    if (!obs->is_array_of_tables()) {
      throw ScenarioError(file, line_of(*obs), "obstacle", "expected [[obstacle]] tables");
    }
    std::size_t index = 0;
    for (const auto& node : *obs->as_array()) {
      Reader o{file, *node.as_table(), "obstacle[" + std::to_string(index++) + "]", {}};
      Obstacle ob;
      ob.east_m = o.real("east_m", -1e5, 1e5, std::nullopt);
      ob.north_m = o.real("north_m", -1e5, 1e5, std::nullopt);
      ob.length_m = o.real("length_m", 0.05, 50, 1.0);
      ob.width_m = o.real("width_m", 0.05, 50, 1.0);
      ob.height_m = o.real("height_m", 0.05, 10, 1.0);
      ob.yaw_rad = yaw_from_compass_deg(o.real("heading_deg", -360, 360, 90.0));
      ob.classification = static_cast<int>(o.integer("class", 0, 12, 2));
      o.finish();
      s.obstacles.push_back(ob);
    }
  }

  if (const toml::node* cones = track.get("cones")) {
    if (!cones->is_table())
      throw ScenarioError(file, line_of(*cones), "track.cones", "expected a table");
    Reader c{file, *cones->as_table(), "track.cones", {}};
    ConeLines lines;
    lines.spacing_m = c.real("spacing_m", 0.5, 50, std::nullopt);
    lines.outside_m = c.real("outside_m", 0, 5, lines.outside_m);
    lines.base_m = c.real("base_m", 0.05, 2, lines.base_m);
    lines.height_m = c.real("height_m", 0.05, 2, lines.height_m);
    c.finish();
    const std::vector<Obstacle> placed = cone_lines(s.track, lines);
    s.obstacles.insert(s.obstacles.end(), placed.begin(), placed.end());
  }

  const toml::table& gps = subtable(file, root, "gps", false);
  s.gps = gps_profile_section().defaults();
  if (const toml::node* profile = gps.get("profile")) {
    const std::string v = profile->as_string() ? profile->as_string()->get() : "";
    if (v == "rtk") {
      s.gps = rtk_gps_profile();
    } else if (v != "consumer") {
      throw ScenarioError(file, line_of(*profile), "gps.profile",
                          "expected \"consumer\" or \"rtk\"");
    }
  }
  apply_table(gps_profile_section(), gps, s.gps, file, "gps", {"profile"});
  s.imu = xsens_imu_section().defaults();
  apply_table(xsens_imu_section(), subtable(file, root, "imu", false), s.imu, file, "imu");
  s.lidar = lidar_section().defaults();
  apply_table(lidar_section(), subtable(file, root, "lidar", false), s.lidar, file, "lidar");
  s.lowlevel = lowlevel_firmware_section().defaults();
  apply_table(lowlevel_firmware_section(), subtable(file, root, "lowlevel", false), s.lowlevel,
              file, "lowlevel");
  s.vehicle = vehicle_base ? *vehicle_base : vehicle_section().defaults();
  // [vehicle] holds [sim.vehicle]'s keys, [vehicle.dynamics] the car's figures (as in config).
  const toml::table& vehicle = subtable(file, root, "vehicle", false);
  apply_table(vehicle_section(), vehicle, s.vehicle, file, "vehicle", {"dynamics"});
  apply_table(config::vehicle_dynamics_section(), subtable(file, vehicle, "dynamics", false),
              static_cast<config::VehicleDynamics&>(s.vehicle), file, "vehicle.dynamics");
  if (s.lidar.start_angle_deg <= s.lidar.end_angle_deg) {
    throw ScenarioError(file, 1, "lidar.start_angle_deg", "must be greater than end_angle_deg");
  }
  return s;
}

Scenario load_scenario(const std::filesystem::path& path, const VehicleParams* vehicle_base) {
  std::ifstream in(path);
  if (!in) throw ScenarioError(path.string(), 0, "", "cannot open the scenario file");
  std::stringstream buf;
  buf << in.rdbuf();
  return parse_scenario(buf.str(), path.string(), vehicle_base);
}

}  // namespace fsae::sim
