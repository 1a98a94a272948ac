#include "sim/scenario/track.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace fsae::sim {

const char* to_string(Verge v) {
  switch (v) {
    case Verge::none:
      return "none";
    case Verge::grass:
      return "grass";
    case Verge::curb:
      return "curb";
  }
  return "?";
}

Track::Track(std::vector<TrackPoint> points, bool closed, TrackSurface surface)
    : points_(std::move(points)), closed_(closed), surface_(surface) {
  if (points_.size() < 2) throw std::invalid_argument("a track needs at least 2 points");
  station_.push_back(0);
  for (std::size_t i = 0; i < segments(); ++i) {
    const auto& a = points_[i];
    const auto& b = points_[(i + 1) % points_.size()];
    const double len = std::hypot(b.east_m - a.east_m, b.north_m - a.north_m);
    if (len < 1e-6) {
      throw std::invalid_argument("track point " + std::to_string(i + 1) +
                                  " repeats the one before it");
    }
    length_m_ += len;
    station_.push_back(length_m_);
  }
}

void Track::locate_segment(std::size_t i, double e, double n, TrackWhere& w,
                           double& best_d2) const {
  const auto& a = points_[i];
  const auto& b = points_[(i + 1) % points_.size()];
  const double dx = b.east_m - a.east_m, dy = b.north_m - a.north_m;
  const double len2 = dx * dx + dy * dy;
  const double t = std::clamp(((e - a.east_m) * dx + (n - a.north_m) * dy) / len2, 0.0, 1.0);
  const double px = a.east_m + t * dx, py = a.north_m + t * dy;
  const double d2 = (e - px) * (e - px) + (n - py) * (n - py);
  if (d2 >= best_d2) return;
  best_d2 = d2;
  const double len = std::sqrt(len2);
  w.segment = i;
  w.station_m = station_[i] + t * len;
  // Signed by the cross product: + when the point is left of the direction of travel.
  w.offset_m = (dx * (n - a.north_m) - dy * (e - a.east_m)) / len;
  w.heading_rad = std::atan2(dy, dx);
  w.half_width_m = w.offset_m >= 0 ? a.left_m : a.right_m;
  w.verge = a.verge;
}

TrackWhere Track::locate(double east_m, double north_m) const {
  TrackWhere w;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < segments(); ++i) locate_segment(i, east_m, north_m, w, best);
  return w;
}

TrackWhere Track::locate(double east_m, double north_m,
                         const std::vector<std::size_t>& candidates) const {
  if (candidates.empty()) return locate(east_m, north_m);
  TrackWhere w;
  double best = std::numeric_limits<double>::infinity();
  for (const std::size_t i : candidates) locate_segment(i, east_m, north_m, w, best);
  return w;
}

std::vector<std::size_t> Track::segments_near(double east_m, double north_m,
                                              double radius_m) const {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < segments(); ++i) {
    TrackWhere w;
    double d2 = std::numeric_limits<double>::infinity();
    locate_segment(i, east_m, north_m, w, d2);
    if (d2 <= radius_m * radius_m) out.push_back(i);
  }
  return out;
}

// Smooth value noise: a hash per grid node, bilinear between them, so the grass is the same
// surface on every scan (a rough but fixed field, not per-ray noise).
double Track::grass_noise(double e, double n) const {
  const double gx = e / surface_.grass_cell_m, gy = n / surface_.grass_cell_m;
  const double fx = std::floor(gx), fy = std::floor(gy);
  const auto node = [](std::int64_t x, std::int64_t y) {
    auto h = static_cast<std::uint64_t>(x) * 0x9E3779B97F4A7C15ULL ^
             static_cast<std::uint64_t>(y) * 0xC2B2AE3D27D4EB4FULL;
    h ^= h >> 31;
    h *= 0xBF58476D1CE4E5B9ULL;
    h ^= h >> 29;
    return static_cast<double>(h >> 11) / 9007199254740992.0 * 2.0 - 1.0;  // [-1, 1)
  };
  const auto ix = static_cast<std::int64_t>(fx), iy = static_cast<std::int64_t>(fy);
  const double tx = gx - fx, ty = gy - fy;
  const double v0 = node(ix, iy) * (1 - tx) + node(ix + 1, iy) * tx;
  const double v1 = node(ix, iy + 1) * (1 - tx) + node(ix + 1, iy + 1) * tx;
  return surface_.grass_roughness_m * (v0 * (1 - ty) + v1 * ty);
}

double Track::height_m(const TrackWhere& w, double east_m, double north_m,
                       SurfaceKind* kind) const {
  const double d = std::abs(w.offset_m);
  const double edge_z = -surface_.cross_fall * w.half_width_m;
  SurfaceKind k = SurfaceKind::road;
  double z = -surface_.cross_fall * d;
  if (d > w.half_width_m) {
    switch (w.verge) {
      case Verge::grass:
        k = SurfaceKind::grass;
        z = edge_z + grass_noise(east_m, north_m);
        break;
      case Verge::curb:
        k = SurfaceKind::curb;
        z = edge_z + surface_.curb_height_m;
        break;
      case Verge::none:
        k = SurfaceKind::ground;
        z = edge_z;
        break;
    }
  }
  if (kind) *kind = k;
  return z;
}

void Track::pose_at(double station_m, double& east_m, double& north_m, double& heading_rad) const {
  double s = station_m;
  if (closed_) s = std::fmod(std::fmod(s, length_m_) + length_m_, length_m_);
  s = std::clamp(s, 0.0, length_m_);
  std::size_t i = 0;
  while (i + 1 < segments() && station_[i + 1] < s) ++i;
  const auto& a = points_[i];
  const auto& b = points_[(i + 1) % points_.size()];
  const double t = (s - station_[i]) / (station_[i + 1] - station_[i]);
  east_m = a.east_m + t * (b.east_m - a.east_m);
  north_m = a.north_m + t * (b.north_m - a.north_m);
  heading_rad = std::atan2(b.north_m - a.north_m, b.east_m - a.east_m);
}

}  // namespace fsae::sim
