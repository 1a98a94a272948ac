#include "control/map/wyp_format.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <optional>
#include <system_error>

#include "control/map/geo.hpp"
#include "control/map/map_build.hpp"

namespace fsae::control::map {

namespace {

constexpr std::size_t kMaxFields = 6;

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}

std::optional<double> to_double(std::string_view s) {
  s = trim(s);
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc{} || ptr != s.data() + s.size() || s.empty() || !std::isfinite(v)) {
    return std::nullopt;
  }
  return v;
}

bool is_index(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s) {
    if (c < '0' || c > '9') return false;
  }
  return true;
}

struct Fields {
  std::array<std::string_view, kMaxFields> f{};
  std::size_t n = 0;
  bool too_many = false;
};

Fields split(std::string_view line) {
  Fields out;
  while (true) {
    const auto comma = line.find(',');
    if (out.n == kMaxFields) {
      out.too_many = true;
      return out;
    }
    out.f[out.n++] = trim(line.substr(0, comma));
    if (comma == std::string_view::npos) return out;
    line.remove_prefix(comma + 1);
  }
}

class Parser {
 public:
  Parser(std::string_view source, Map& out) : source_(source), map_(out) { clear(map_); }

  Status line(std::string_view raw, std::size_t number) {
    number_ = number;
    std::string_view s = raw;
    if (const auto hash = s.find('#'); hash != std::string_view::npos) s = s.substr(0, hash);
    s = trim(s);
    if (s.empty()) return Status::success();
    const Fields fields = split(s);
    if (fields.too_many)
      return fail("too many fields (at most " + std::to_string(kMaxFields) + ")");
    const std::string_view head = fields.f[0];
    if (head.empty()) return fail("empty record type");
    switch (head.front()) {
      case 'V':
        return version(head, fields);
      case 'D':
        return datum(head, fields);
      case 'C':
        return closed(head, fields);
      case 'F':
        return point(head.substr(1), fields, PointKind::fence_post);
      case 'I':
        return point(head.substr(1), fields, PointKind::detected_post);
      case 'R':
        if (version_ != WypVersion::v3) return fail("'R' (racing line) needs version 3 ('V,3')");
        return point(head.substr(1), fields, PointKind::racing_line_point);
      default:
        return point(head, fields, PointKind::waypoint);
    }
  }

  Status finish() {
    if (!map_.has_datum) {
      return Status::failure(std::string(source_) + ": no datum line (D,<lat>,<lon>)");
    }
    return Status::success();
  }

 private:
  Status fail(const std::string& what) const {
    return Status::failure(std::string(source_) + ":" + std::to_string(number_) + ": " + what);
  }

  Status version(std::string_view head, const Fields& f) {
    if (head != "V" || f.n != 2) return fail("version header must be 'V,<n>'");
    if (records_before_version_) return fail("version header must come before every other record");
    if (f.f[1] == "1") {
      version_ = WypVersion::v1_legacy;
    } else if (f.f[1] == "2") {
      version_ = WypVersion::v2;
    } else if (f.f[1] == "3") {
      version_ = WypVersion::v3;
    } else {
      return fail("unsupported version '" + std::string(f.f[1]) + "' (known: 1, 2, 3)");
    }
    records_before_version_ = true;
    return Status::success();
  }

  Status datum(std::string_view head, const Fields& f) {
    records_before_version_ = true;
    if (head != "D" || f.n < 3 || f.n > 4) return fail("datum must be 'D,<lat>,<lon>[,<alt_m>]'");
    if (map_.has_datum) return fail("second datum line (the datum is given once)");
    const auto lat = to_double(f.f[1]);
    const auto lon = to_double(f.f[2]);
    const auto alt = f.n == 4 ? to_double(f.f[3]) : std::optional<double>(0.0);
    if (!lat || !lon || !alt) return fail("datum value is not a finite number");
    const Datum d{*lat, *lon, *alt};
    if (Status s = check_datum(d); !s.ok()) return fail(s.error);
    map_.datum = d;
    map_.has_datum = true;
    frame_.emplace(d);
    return Status::success();
  }

  Status closed(std::string_view head, const Fields& f) {
    records_before_version_ = true;
    if (version_ == WypVersion::v1_legacy) {
      return fail("'C' (closed map) needs version 2 or 3 ('V,2')");
    }
    if (head != "C" || f.n != 2 || (f.f[1] != "0" && f.f[1] != "1")) {
      return fail("closed flag must be 'C,0' or 'C,1'");
    }
    map_.closed = f.f[1] == "1";
    return Status::success();
  }

  Status point(std::string_view index, const Fields& f, PointKind kind) {
    records_before_version_ = true;
    const std::string name = point_kind_name(kind);
    // F and I may drop their index (it is ignored anyway); a waypoint's index is its record type.
    const bool bare_post = index.empty() && kind != PointKind::waypoint;
    if (!bare_post && !is_index(index)) {
      return fail("unknown record '" + std::string(f.f[0]) + "' (expected V, D, C, F<n>, I<n> or " +
                  "a waypoint index)");
    }
    const bool waypoint = kind == PointKind::waypoint;
    const bool v3 = version_ == WypVersion::v3;
    const std::size_t max_fields = waypoint ? (v3 ? 6 : 4) : 3;
    if (f.n < 3 || f.n > max_fields || (waypoint && f.n == 5)) {
      return fail(name + " needs " + (waypoint ? (v3 ? "3, 4 or 6" : "3 or 4") : "3") +
                  " fields, got " + std::to_string(f.n) +
                  (waypoint && !v3 && f.n > 4 ? " (road edges need version 3, 'V,3')" : ""));
    }
    if (!frame_) return fail(name + " before the datum line");
    const auto a = to_double(f.f[1]);
    const auto b = to_double(f.f[2]);
    if (!a || !b) return fail(name + " coordinate is not a finite number");
    EnuPoint p;
    if (version_ != WypVersion::v1_legacy) {
      const GeoPoint g{*a, *b};
      if (!valid_geo(g)) return fail(name + " latitude/longitude out of range");
      p = frame_->to_enu(g);
    } else {
      const auto g = legacy_xy_to_geo({map_.datum.lat_deg, map_.datum.lon_deg}, *a, *b);
      if (!g || !valid_geo(*g)) {
        return fail(name + " cannot be converted from the original projection at this latitude");
      }
      p = frame_->to_enu(*g);
    }
    double speed = 0.0;
    if (f.n >= 4) {
      const auto v = to_double(f.f[3]);
      if (!v) return fail("speed limit is not a finite number");
      speed = *v;
    }
    Status s = waypoint ? append_waypoint(map_, p, speed) : append_point(map_, kind, p);
    if (!s.ok()) return fail(name + ": " + s.error);
    if (f.n == 6) {
      const auto left = to_double(f.f[4]);
      const auto right = to_double(f.f[5]);
      if (!left || !right) return fail("road edge is not a finite number");
      s = set_waypoint_edges(map_, map_.waypoint_count - 1, *left, *right);
      if (!s.ok()) return fail(name + ": " + s.error);
    }
    return Status::success();
  }

  std::string_view source_;
  Map& map_;
  std::size_t number_ = 0;
  WypVersion version_ = WypVersion::v1_legacy;
  bool records_before_version_ = false;
  std::optional<LocalFrame> frame_;
};

void append_number(std::string& out, double v) {
  // Shortest text that reads back to the same double.
  std::array<char, 32> buf{};
  const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  out.append(buf.data(), r.ptr);
}

// The prefix ('F', 'I' or none) and index; written with to_chars because g++ 12 -O3 flags
// `"F" + std::to_string(i)` with a false -Wrestrict.
void append_record(std::string& out, char prefix, std::size_t index, double a, double b) {
  if (prefix != 0) out.push_back(prefix);
  std::array<char, 24> buf{};
  const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), index);
  out.append(buf.data(), r.ptr);
  out.push_back(',');
  append_number(out, a);
  out.push_back(',');
  append_number(out, b);
}

}  // namespace

Status parse_wyp(std::string_view text, std::string_view source, Map& out) {
  Parser parser(source, out);
  std::size_t number = 0;
  while (!text.empty()) {
    const auto nl = text.find('\n');
    ++number;
    if (Status s = parser.line(text.substr(0, nl), number); !s.ok()) return s;
    if (nl == std::string_view::npos) break;
    text.remove_prefix(nl + 1);
  }
  return parser.finish();
}

Status format_wyp(const Map& m, WypVersion version, std::string& out) {
  out.clear();
  if (!m.has_datum) return Status::failure("map has no datum");
  const LocalFrame frame(m.datum);
  const GeoPoint datum{m.datum.lat_deg, m.datum.lon_deg};
  const bool v2 = version != WypVersion::v1_legacy;
  const bool v3 = version == WypVersion::v3 || m.has_edges() || m.racing_line_count > 0;
  if (!v2) {
    if (m.closed) return Status::failure("version 1 cannot store a closed map; use version 2");
    for (const auto& w : m.route()) {
      if (w.speed_limit_mps > 0.0) {
        return Status::failure("version 1 cannot store speed limits; use version 2");
      }
    }
    if (m.has_edges()) return Status::failure("version 1 cannot store road edges; use version 3");
    if (m.racing_line_count > 0) {
      return Status::failure("version 1 cannot store a racing line; use version 3");
    }
  }
  auto coords = [&](const EnuPoint& p) {
    const GeoPoint g = frame.to_geo(p);
    return v2 ? std::array<double, 2>{g.lat_deg, g.lon_deg} : [&] {
      const EnuPoint xy = legacy_geo_to_xy(datum, g);
      return std::array<double, 2>{xy.east_m, xy.north_m};
    }();
  };
  out.reserve(64 * (m.waypoint_count + m.fence_count + m.detected_count + m.racing_line_count) +
              128);
  if (v3) {
    out += "# fsae-auto map: version 3, positions as WGS-84 latitude,longitude in degrees; ";
    out += "waypoints <n>,lat,lon,speed_mps,left_edge_m,right_edge_m; R: racing line\n";
    out += "V,3\n";
  } else if (v2) {
    out += "# fsae-auto map: version 2, positions as WGS-84 latitude,longitude in degrees\n";
    out += "V,2\n";
  }
  out += "D,";
  append_number(out, m.datum.lat_deg);
  out.push_back(',');
  append_number(out, m.datum.lon_deg);
  if (v2) {
    out.push_back(',');
    append_number(out, m.datum.alt_m);
    out += m.closed ? "\nC,1" : "\nC,0";
  }
  out.push_back('\n');
  for (std::size_t i = 0; i < m.waypoint_count; ++i) {
    const auto c = coords(m.waypoints[i].pos);
    append_record(out, 0, i, c[0], c[1]);
    const Waypoint& w = m.waypoints[i];
    const bool edges = v3 && (w.left_edge_m > 0.0 || w.right_edge_m > 0.0);
    if (w.speed_limit_mps > 0.0 || edges) {
      out.push_back(',');
      append_number(out, w.speed_limit_mps);
    }
    if (edges) {
      out.push_back(',');
      append_number(out, w.left_edge_m);
      out.push_back(',');
      append_number(out, w.right_edge_m);
    }
    out.push_back('\n');
  }
  for (std::size_t i = 0; i < m.fence_count; ++i) {
    const auto c = coords(m.fence_posts[i]);
    append_record(out, 'F', i, c[0], c[1]);
    out.push_back('\n');
  }
  for (std::size_t i = 0; i < m.detected_count; ++i) {
    const auto c = coords(m.detected_posts[i]);
    append_record(out, 'I', i, c[0], c[1]);
    out.push_back('\n');
  }
  for (std::size_t i = 0; i < m.racing_line_count; ++i) {
    const auto c = coords(m.racing_line_points[i]);
    append_record(out, 'R', i, c[0], c[1]);
    out.push_back('\n');
  }
  return Status::success();
}

}  // namespace fsae::control::map
