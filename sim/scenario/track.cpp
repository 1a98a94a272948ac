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
  for (const auto& p : points_)
    max_half_width_m_ = std::max({max_half_width_m_, p.left_m, p.right_m});
  build_index();
}

double Track::segment_distance(std::size_t i, double e, double n) const {
  TrackWhere w;
  double d2 = std::numeric_limits<double>::infinity();
  locate_segment(i, e, n, w, d2);
  return std::sqrt(d2);
}

// A cell lists segment j if j's distance to the cell centre is within the nearest segment's
// distance plus the cell's diagonal: for any point in the cell, its nearest segment is listed.
void Track::build_index() {
  double e_min = 1e18, e_max = -1e18, n_min = 1e18, n_max = -1e18;
  for (const auto& p : points_) {
    e_min = std::min(e_min, p.east_m), e_max = std::max(e_max, p.east_m);
    n_min = std::min(n_min, p.north_m), n_max = std::max(n_max, p.north_m);
  }
  grid_e0_m_ = e_min - kIndexMarginM;
  grid_n0_m_ = n_min - kIndexMarginM;
  grid_w_ = static_cast<std::size_t>(std::ceil((e_max - e_min + 2 * kIndexMarginM) / kIndexCellM));
  grid_h_ = static_cast<std::size_t>(std::ceil((n_max - n_min + 2 * kIndexMarginM) / kIndexCellM));
  grid_.assign(grid_w_ * grid_h_, {});
  const double diagonal = kIndexCellM * std::sqrt(2.0);
  std::vector<double> d(segments());
  for (std::size_t gy = 0; gy < grid_h_; ++gy) {
    for (std::size_t gx = 0; gx < grid_w_; ++gx) {
      const double ce = grid_e0_m_ + (static_cast<double>(gx) + 0.5) * kIndexCellM;
      const double cn = grid_n0_m_ + (static_cast<double>(gy) + 0.5) * kIndexCellM;
      double best = std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i < segments(); ++i)
        best = std::min(best, d[i] = segment_distance(i, ce, cn));
      auto& cell = grid_[gy * grid_w_ + gx];
      for (std::size_t i = 0; i < segments(); ++i) {
        if (d[i] <= best + diagonal) cell.push_back(static_cast<std::uint32_t>(i));
      }
    }
  }
}

double Track::min_height_m() const {
  return -surface_.cross_fall * max_half_width_m_ - surface_.grass_roughness_m - 1e-3;
}
double Track::max_height_m() const {
  return std::max(surface_.curb_height_m, surface_.grass_roughness_m) + 1e-3;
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
  const double fx = (east_m - grid_e0_m_) / kIndexCellM, fy = (north_m - grid_n0_m_) / kIndexCellM;
  if (fx >= 0 && fy >= 0 && fx < static_cast<double>(grid_w_) &&
      fy < static_cast<double>(grid_h_)) {
    const auto& cell = grid_[static_cast<std::size_t>(fy) * grid_w_ + static_cast<std::size_t>(fx)];
    for (const std::uint32_t i : cell) locate_segment(i, east_m, north_m, w, best);
    return w;
  }
  for (std::size_t i = 0; i < segments(); ++i) locate_segment(i, east_m, north_m, w, best);
  return w;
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
