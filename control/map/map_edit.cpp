#include "control/map/map_edit.hpp"

#include <algorithm>
#include <string>

#include "control/map/geo.hpp"
#include "control/map/map_build.hpp"

namespace fsae::control::map {

namespace {

Status index_error(const char* what, std::size_t index, std::size_t count) {
  return Status::failure(std::string(what) + " index " + std::to_string(index) +
                         " is out of range (the map has " + std::to_string(count) + ")");
}

// A checked ENU position for a command's lat/lon.
Status locate(const Map& m, const GeoPoint& g, EnuPoint& out) {
  if (!m.has_datum) return Status::failure("the map has no datum; set one first");
  if (!valid_geo(g)) return Status::failure("position is not a valid latitude/longitude");
  out = LocalFrame(m.datum).to_enu(g);
  return check_point(out);
}

template <class T, std::size_t N>
void erase_at(std::array<T, N>& a, std::size_t& count, std::size_t index) {
  std::copy(a.begin() + static_cast<std::ptrdiff_t>(index + 1),
            a.begin() + static_cast<std::ptrdiff_t>(count),
            a.begin() + static_cast<std::ptrdiff_t>(index));
  --count;
}

struct Apply {
  Map& m;

  Status operator()(const edit::InsertWaypoint& c) const {
    if (c.index > m.waypoint_count)
      return index_error("waypoint insert", c.index, m.waypoint_count);
    if (m.waypoint_count >= kMaxWaypoints) {
      return Status::failure("too many waypoints (at most " + std::to_string(kMaxWaypoints) + ")");
    }
    if (Status s = check_speed_limit(c.speed_limit_mps); !s.ok()) return s;
    EnuPoint p;
    if (Status s = locate(m, c.at, p); !s.ok()) return s;
    const auto first = m.waypoints.begin() + static_cast<std::ptrdiff_t>(c.index);
    std::copy_backward(first, m.waypoints.begin() + static_cast<std::ptrdiff_t>(m.waypoint_count),
                       m.waypoints.begin() + static_cast<std::ptrdiff_t>(m.waypoint_count + 1));
    *first = Waypoint{p, c.speed_limit_mps};
    ++m.waypoint_count;
    return Status::success();
  }
  Status operator()(const edit::MoveWaypoint& c) const {
    if (c.index >= m.waypoint_count) return index_error("waypoint", c.index, m.waypoint_count);
    EnuPoint p;
    if (Status s = locate(m, c.to, p); !s.ok()) return s;
    m.waypoints[c.index].pos = p;
    return Status::success();
  }
  Status operator()(const edit::DeleteWaypoint& c) const {
    if (c.index >= m.waypoint_count) return index_error("waypoint", c.index, m.waypoint_count);
    erase_at(m.waypoints, m.waypoint_count, c.index);
    return Status::success();
  }
  Status operator()(const edit::SetSpeedLimit& c) const {
    if (c.index >= m.waypoint_count) return index_error("waypoint", c.index, m.waypoint_count);
    if (Status s = check_speed_limit(c.speed_limit_mps); !s.ok()) return s;
    m.waypoints[c.index].speed_limit_mps = c.speed_limit_mps;
    return Status::success();
  }
  Status operator()(const edit::InsertFencePost& c) const {
    EnuPoint p;
    if (Status s = locate(m, c.at, p); !s.ok()) return s;
    return append_point(m, PointKind::fence_post, p);
  }
  Status operator()(const edit::MoveFencePost& c) const {
    if (c.index >= m.fence_count) return index_error("fence post", c.index, m.fence_count);
    EnuPoint p;
    if (Status s = locate(m, c.to, p); !s.ok()) return s;
    m.fence_posts[c.index] = p;
    return Status::success();
  }
  Status operator()(const edit::DeleteFencePost& c) const {
    if (c.index >= m.fence_count) return index_error("fence post", c.index, m.fence_count);
    erase_at(m.fence_posts, m.fence_count, c.index);
    return Status::success();
  }
  Status operator()(const edit::SetDatum& c) const {
    if (Status s = check_datum(c.datum); !s.ok()) return s;
    if (!m.has_datum) {
      m.datum = c.datum;
      m.has_datum = true;
      return Status::success();
    }
    // Every point is re-expressed at the new datum; check them all before changing any.
    const LocalFrame from(m.datum);
    const LocalFrame to(c.datum);
    auto move = [&](const EnuPoint& p) { return to.to_enu(from.to_geo(p)); };
    auto all_fit = [&](auto points) {
      return std::all_of(points.begin(), points.end(),
                         [&](const auto& p) { return check_point(move(p)).ok(); });
    };
    bool fits = all_fit(m.fences()) && all_fit(m.detected());
    for (const auto& w : m.route()) fits = fits && check_point(move(w.pos)).ok();
    if (!fits) {
      return Status::failure("a point of the map would be more than " +
                             std::to_string(static_cast<int>(kMaxRangeFromDatum_m)) +
                             " m from the new datum");
    }
    for (std::size_t i = 0; i < m.waypoint_count; ++i)
      m.waypoints[i].pos = move(m.waypoints[i].pos);
    for (std::size_t i = 0; i < m.fence_count; ++i) m.fence_posts[i] = move(m.fence_posts[i]);
    for (std::size_t i = 0; i < m.detected_count; ++i) {
      m.detected_posts[i] = move(m.detected_posts[i]);
    }
    m.datum = c.datum;
    return Status::success();
  }
  Status operator()(const edit::SetClosed& c) const {
    m.closed = c.closed;
    return Status::success();
  }
};

}  // namespace

Status apply_edit(Map& m, const MapEdit& command) {
  return std::visit(Apply{m}, command);
}

}  // namespace fsae::control::map
