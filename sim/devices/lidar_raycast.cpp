#include "sim/devices/lidar_raycast.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fsae::sim {
namespace {

constexpr double kDeg = M_PI / 180.0;
// March step along a ray, then bisection to the surface. 0.2 m is below the grass cell and
// far below a curb face's extent along a grazing ray, so no feature is stepped over.
constexpr double kMarchStepM = 0.2;

}  // namespace

LidarRaycaster::LidarRaycaster(const LidarParams& params, const Track& track,
                               std::vector<Obstacle> obstacles)
    : p_(params), track_(track), obstacles_(std::move(obstacles)) {}

void body_to_enu(const CarPose& car, double bx, double by, double bz, double& e, double& n,
                 double& u) {
  const double cy = std::cos(car.yaw_rad), sy = std::sin(car.yaw_rad);
  const double cp = std::cos(car.pitch_rad), sp = std::sin(car.pitch_rad);
  const double cr = std::cos(car.roll_rad), sr = std::sin(car.roll_rad);
  e = cy * cp * bx + (cy * sp * sr - sy * cr) * by + (cy * sp * cr + sy * sr) * bz;
  n = sy * cp * bx + (sy * sp * sr + cy * cr) * by + (sy * sp * cr - cy * sr) * bz;
  u = -sp * bx + cp * sr * by + cp * cr * bz;
}

void LidarRaycaster::origin(const CarPose& car, double& e, double& n, double& u) const {
  double de = 0, dn = 0, du = 0;
  body_to_enu(car, p_.mount_x_m, p_.mount_y_m, p_.mount_z_m, de, dn, du);
  const auto w = track_.locate(car.east_m, car.north_m);
  e = car.east_m + de;
  n = car.north_m + dn;
  u = track_.height_m(w, car.east_m, car.north_m) + du;
}

bool LidarRaycaster::cast(double e, double n, double u, double de, double dn, double du,
                          LidarHit& hit) const {
  double best = p_.range_max_m;
  bool found = false;
  // Boxes: slab test in each box's own frame, from the ground under it to its top.
  for (std::size_t i = 0; i < obstacles_.size(); ++i) {
    const Obstacle& o = obstacles_[i];
    const double c = std::cos(o.yaw_rad), s = std::sin(o.yaw_rad);
    const double rx = e - o.east_m, ry = n - o.north_m;
    const double ox = c * rx + s * ry, oy = -s * rx + c * ry;  // origin in the box frame
    const double dx = c * de + s * dn, dy = -s * de + c * dn;
    double t0 = 0, t1 = best;
    const auto slab = [&](double origin, double dir, double half) {
      if (std::abs(dir) < 1e-12) return std::abs(origin) <= half;
      double a = (-half - origin) / dir, b = (half - origin) / dir;
      if (a > b) std::swap(a, b);
      t0 = std::max(t0, a);
      t1 = std::min(t1, b);
      return t0 <= t1;
    };
    if (!slab(ox, dx, o.length_m / 2) || !slab(oy, dy, o.width_m / 2)) continue;
    const auto w = track_.locate(o.east_m, o.north_m);
    const double base = track_.height_m(w, o.east_m, o.north_m);
    const double z_in = u + du * t0;
    if (z_in < base || z_in > base + o.height_m) continue;  // passes over or hits the ground first
    if (t0 < best && t0 >= p_.range_min_m) {
      best = t0;
      found = true;
      hit.kind = HitKind::obstacle;
      hit.obstacle = static_cast<int>(i);
    }
  }
  // Ground: march where the ray is inside the band the surface can occupy, then bisect.
  if (du < 0) {
    // The ray can meet the ground only between the highest and the lowest ground heights.
    double t = std::max(p_.range_min_m, (u - track_.max_height_m()) / -du);
    const double t_end = std::min(best, (u - track_.min_height_m()) / -du + kMarchStepM);
    double prev = t;
    bool below = false;
    for (; t <= t_end; t += kMarchStepM) {
      const double pe = e + de * t, pn = n + dn * t;
      const auto w = track_.locate(pe, pn);
      if (u + du * t <= track_.height_m(w, pe, pn)) {
        below = true;
        break;
      }
      prev = t;
    }
    if (below && t < best) {
      double lo = prev, hi = t;
      for (int k = 0; k < 12; ++k) {
        const double mid = 0.5 * (lo + hi);
        const auto w = track_.locate(e + de * mid, n + dn * mid);
        if (u + du * mid <= track_.height_m(w, e + de * mid, n + dn * mid)) {
          hi = mid;
        } else {
          lo = mid;
        }
      }
      SurfaceKind kind{};
      const auto w = track_.locate(e + de * hi, n + dn * hi);
      (void)track_.height_m(w, e + de * hi, n + dn * hi, &kind);
      if (hi >= p_.range_min_m) {
        best = hi;
        found = true;
        hit.obstacle = -1;
        hit.kind = kind == SurfaceKind::road    ? HitKind::road
                   : kind == SurfaceKind::grass ? HitKind::grass
                   : kind == SurfaceKind::curb  ? HitKind::curb
                                                : HitKind::ground;
      }
    }
  }
  hit.range_m = best;
  return found;
}

void LidarRaycaster::scan(const CarPose& car, double resolution_deg, Rng& rng,
                          std::vector<LidarHit>& out) const {
  out.clear();
  double e = 0, n = 0, u = 0;
  origin(car, e, n, u);
  const double pitch = p_.mount_pitch_deg * kDeg;
  const double mount_yaw = p_.mount_yaw_deg * kDeg;
  const auto steps =
      static_cast<int>(std::floor((p_.start_angle_deg - p_.end_angle_deg) / resolution_deg + 1e-9));
  for (int i = 0; i <= steps; ++i) {
    const double a = (p_.start_angle_deg - i * resolution_deg) * kDeg;  // left to right
    for (std::uint8_t layer = 0; layer < kLidarLayers; ++layer) {
      const double el = kLayerElevationDeg[layer] * kDeg;
      // Lidar frame (x forward, y left, z up), then the nose-down mount pitch about y.
      const double lx = std::cos(el) * std::cos(a), ly = std::cos(el) * std::sin(a);
      const double lz = std::sin(el);
      const double mx = lx * std::cos(pitch) + lz * std::sin(pitch);
      const double mz = lz * std::cos(pitch) - lx * std::sin(pitch);
      // The mount's yaw on the body, then the body's attitude.
      const double bx = mx * std::cos(mount_yaw) - ly * std::sin(mount_yaw);
      const double by = mx * std::sin(mount_yaw) + ly * std::cos(mount_yaw);
      double de = 0, dn = 0, du = 0;
      body_to_enu(car, bx, by, mz, de, dn, du);
      LidarHit hit;
      if (!cast(e, n, u, de, dn, du, hit)) continue;
      hit.layer = layer;
      hit.angle_rad = a;
      hit.range_m = std::max(p_.range_min_m, hit.range_m + gaussian(rng, p_.range_noise_m));
      out.push_back(hit);
    }
  }
}

}  // namespace fsae::sim
