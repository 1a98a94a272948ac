#include "estimation/road_edges/road_edges.hpp"

#include <algorithm>
#include <cmath>

#include "estimation/angles.hpp"
#include "estimation/road_edges/change_point.hpp"
#include "estimation/road_edges/line_fit.hpp"

namespace fsae::estimation {

namespace {
// Fewest points on either side of a change-point split: a line through fewer says little.
constexpr std::size_t kMinChangePointPart = 4;
}  // namespace

RoadEdgeDetector::RoadEdgeDetector(const RoadEdgeParams& params)
    : params_(params),
      cos_mount_roll_(std::cos(params.mount_roll_deg * kDegToRad)),
      sin_mount_roll_(std::sin(params.mount_roll_deg * kDegToRad)) {
  trackers_[0].pos_m = params_.kf_init_left_m;
  trackers_[1].pos_m = params_.kf_init_right_m;
  for (Tracker& t : trackers_) t.p00_m2 = t.p11_m2ps2 = 1.0;
}

std::size_t RoadEdgeDetector::project_layer(const RoadScanInput& scan,
                                            std::uint8_t layer) noexcept {
  // Level frame = Rx(roll) · Ry(pitch down) · lidar frame (x forward, y left, z up). The lidar
  // tilted down by the mount, the car nose-up by the IMU's pitch: they cancel in part.
  const double down = params_.mount_pitch_deg * kDegToRad - scan.vehicle_pitch_rad;
  const double roll = params_.mount_roll_deg * kDegToRad + scan.vehicle_roll_rad;
  const double cp = std::cos(down), sp = std::sin(down);
  const double cr = std::cos(roll), sr = std::sin(roll);
  const double max_range2 = params_.max_range_m * params_.max_range_m;
  std::size_t n = 0;
  for (const LidarScanPoint& p : scan.points) {
    if (p.layer != layer || p.echo != 0) continue;  // the first echo only, as the original
    const double x1 = cp * p.x_m + sp * p.z_m;      // about y: pitch
    const double z1 = -sp * p.x_m + cp * p.z_m;
    const double y2 = cr * p.y_m - sr * z1;  // about x: roll
    const double z2 = sr * p.y_m + cr * z1;
    if (x1 <= 0 || x1 * x1 + y2 * y2 >= max_range2) continue;
    if (n == work_.size()) break;
    work_[n++] = {y2, x1, z2};
  }
  // Left to right: by bearing, i.e. by lateral over forward, descending.
  std::sort(work_.begin(), work_.begin() + static_cast<std::ptrdiff_t>(n),
            [](const Planar& a, const Planar& b) {
              return a.lateral_m * b.forward_m > b.lateral_m * a.forward_m;
            });
  return n;
}

bool RoadEdgeDetector::find_seed(std::size_t n, std::size_t& begin) const noexcept {
  const auto s = static_cast<std::size_t>(params_.seed_points);
  if (n < s) return false;
  // The point straight ahead, then windows around it alternately right and left of centre.
  std::size_t centre = 0;
  double best = 1e300;
  for (std::size_t i = 0; i < n; ++i) {
    const double a = std::fabs(work_[i].lateral_m / work_[i].forward_m);
    if (a < best) best = a, centre = i;
  }
  const auto first = static_cast<std::ptrdiff_t>(centre) - static_cast<std::ptrdiff_t>(s / 2);
  const auto last_begin = static_cast<std::ptrdiff_t>(n - s);
  const auto step = static_cast<std::ptrdiff_t>(std::max<std::size_t>(1, s / 2));
  for (std::ptrdiff_t k = 0; k <= last_begin / step + 1; ++k) {
    for (const std::ptrdiff_t b : {first + k * step, first - k * step}) {
      if (b < 0 || b > last_begin) continue;
      LineFit fit;
      for (std::size_t i = 0; i < s; ++i) {
        const Planar& p = work_[static_cast<std::size_t>(b) + i];
        fit.add(p.lateral_m, p.height_m);
      }
      if (std::fabs(fit.slope()) < params_.seed_max_slope &&
          fit.residual_rms() < params_.break_residual_m) {
        begin = static_cast<std::size_t>(b);
        return true;
      }
      if (k == 0) break;  // the centred window has no mirror image
    }
  }
  return false;
}

std::size_t RoadEdgeDetector::grow(std::size_t n, std::size_t seed_begin, Side side,
                                   std::array<Break, kMaxBreaks>& breaks) const noexcept {
  const auto s = static_cast<std::size_t>(params_.seed_points);
  const auto window = static_cast<std::size_t>(params_.fit_window_points);
  const bool right = side == Side::right;
  const auto sign = right ? -1.0 : 1.0;  // lateral distance outwards
  const std::ptrdiff_t di = right ? 1 : -1;
  // The sliding fit holds the last `window` road points, oldest first in `kept`.
  std::array<std::size_t, 64> kept{};
  std::size_t kept_head = 0, kept_count = 0;
  LineFit fit;
  auto keep = [&](std::size_t idx) {
    if (kept_count == window) {
      const Planar& old = work_[kept[kept_head]];
      fit.remove(old.lateral_m, old.height_m);
      kept_head = (kept_head + 1) % kept.size();
      --kept_count;
    }
    kept[(kept_head + kept_count) % kept.size()] = idx;
    ++kept_count;
    fit.add(work_[idx].lateral_m, work_[idx].height_m);
  };
  // The seed, walked from its inner end outwards, so the window ends at its outer edge.
  for (std::size_t k = 0; k < s; ++k) keep(right ? seed_begin + k : seed_begin + s - 1 - k);
  std::size_t last_inlier = right ? seed_begin + s - 1 : seed_begin;
  const auto off_line = [&](std::ptrdiff_t j) {
    const Planar& p = work_[static_cast<std::size_t>(j)];
    const double limit =
        std::max(params_.break_residual_m, params_.break_sigmas * fit.residual_rms());
    return std::fabs(p.height_m - fit.predict(p.lateral_m)) > limit;
  };
  const auto inside = [&](std::ptrdiff_t j) {
    return j >= 0 && j < static_cast<std::ptrdiff_t>(n);
  };
  bool in_break = false;
  int on_run = 0;
  std::size_t found = 0;
  for (std::ptrdiff_t i = static_cast<std::ptrdiff_t>(last_inlier) + di; inside(i); i += di) {
    const Planar& p = work_[static_cast<std::size_t>(i)];
    if (sign * p.lateral_m > params_.max_lateral_m) break;
    if (off_line(i)) {
      on_run = 0;
      if (in_break) continue;
      // Off the line: an edge if enough of the next points are off too, else one noisy point.
      int off = 0;
      for (std::ptrdiff_t j = i, k = 0; k < params_.break_window_points && inside(j);
           j += di, ++k) {
        off += off_line(j) ? 1 : 0;
      }
      if (off < params_.break_confirm_points) continue;
      // A fold, not an edge: the road's crown crossed obliquely (in a bend the crown runs
      // beside the car), where the surface turns to a new slope and stays as smooth as road.
      LineFit beyond;
      std::ptrdiff_t fold_end = i;
      for (int k = 0; k < params_.fold_points && inside(fold_end); fold_end += di, ++k) {
        beyond.add(work_[static_cast<std::size_t>(fold_end)].lateral_m,
                   work_[static_cast<std::size_t>(fold_end)].height_m);
      }
      const double road_sigma =
          std::max(params_.break_residual_m / params_.break_sigmas, fit.residual_rms());
      if (beyond.count() >= params_.fold_points &&
          std::fabs(beyond.slope()) < params_.seed_max_slope &&
          beyond.residual_rms() <= 2.0 * road_sigma) {
        fit = beyond;  // the road goes on along its new slope
        kept_count = 0;
        for (std::ptrdiff_t m = i; m != fold_end; m += di) {
          kept[(kept_head + kept_count++) % kept.size()] = static_cast<std::size_t>(m);
        }
        last_inlier = static_cast<std::size_t>(fold_end - di);
        i = fold_end - di;
        continue;
      }
      in_break = true;
      // The break is seen at the first point clear of the road's line; the edge itself is where
      // the surface changes, at or inwards of it (change_point.hpp), among the road points
      // before it and the verge points after.
      std::array<double, kMaxChangePointRun> xs{}, ys{};
      std::size_t m = 0, k_break = 0;
      const auto back = static_cast<std::ptrdiff_t>(params_.fit_window_points);
      const std::ptrdiff_t inner_end = right ? static_cast<std::ptrdiff_t>(seed_begin)
                                             : static_cast<std::ptrdiff_t>(seed_begin + s - 1);
      std::ptrdiff_t j = i - back * di;
      if ((j - inner_end) * di < 0) j = inner_end;  // not inwards of the seed
      const std::ptrdiff_t last = i + params_.verge_points * di;
      for (; inside(j) && m < xs.size(); j += di) {
        if (j == i) k_break = m;
        const Planar& q = work_[static_cast<std::size_t>(j)];
        xs[m] = sign * q.lateral_m, ys[m] = q.height_m;
        ++m;
        if (j == last) break;
      }
      const std::size_t k = most_likely_split(xs, ys, m, 0, k_break, kMinChangePointPart,
                                              params_.break_residual_m / params_.break_sigmas);
      double edge_lateral = 0.5 * (work_[last_inlier].lateral_m + p.lateral_m);
      if (k < m && k > 0) edge_lateral = sign * 0.5 * (xs[k - 1] + xs[k]);
      const double edge = sign * edge_lateral;
      if (edge >= params_.min_lateral_m && edge <= params_.max_lateral_m &&
          p.forward_m <= params_.max_forward_m && found < kMaxBreaks) {
        breaks[found++] = {edge, p.forward_m, false};
      }
      continue;
    }
    // On the road line. After a break, the road has resumed once enough points in a row are
    // back on it (a pothole, a puddle), and a later break is another candidate.
    if (in_break) {
      if (++on_run < params_.resume_points) continue;
      if (found > 0) breaks[found - 1].resumed = true;  // an obstacle or a hole, not the edge
    }
    in_break = false;
    keep(static_cast<std::size_t>(i));
    last_inlier = static_cast<std::size_t>(i);
    if (std::fabs(fit.slope()) > params_.cutoff_slope) break;
  }
  return found;
}

void RoadEdgeDetector::predict(Tracker& t, std::int64_t now_ns) const noexcept {
  const double dt = std::max(0.0, static_cast<double>(now_ns - t.last_update_ns) * 1e-9);
  if (!t.started) {
    t.started = true;
    t.last_update_ns = now_ns;
    return;
  }
  // x = [pos, vel], F = [[1, dt], [0, 1]] (paper eq. 6); Q grows with dt.
  t.pos_m += t.vel_mps * dt;
  const double p00 = t.p00_m2 + 2 * dt * t.p01_m2ps + dt * dt * t.p11_m2ps2 + params_.kf_q_pos * dt;
  const double p01 = t.p01_m2ps + dt * t.p11_m2ps2;
  const double p11 = t.p11_m2ps2 + params_.kf_q_vel * dt;
  t.p00_m2 = p00, t.p01_m2ps = p01, t.p11_m2ps2 = p11;
  t.last_update_ns = now_ns;
}

void RoadEdgeDetector::update(Tracker& t, double measured_m) const noexcept {
  // H = [1, 0]: the lateral position is measured, its velocity is not.
  const double r = params_.kf_r_pos_m * params_.kf_r_pos_m;
  const double s = t.p00_m2 + r;
  const double k0 = t.p00_m2 / s, k1 = t.p01_m2ps / s;
  const double y = measured_m - t.pos_m;
  t.pos_m += k0 * y;
  t.vel_mps += k1 * y;
  const double p00 = (1 - k0) * t.p00_m2;
  const double p01 = (1 - k0) * t.p01_m2ps;
  const double p11 = t.p11_m2ps2 - k1 * t.p01_m2ps;
  t.p00_m2 = p00, t.p01_m2ps = p01, t.p11_m2ps2 = p11;
}

RoadEdges RoadEdgeDetector::on_scan(const RoadScanInput& scan) noexcept {
  for (Tracker& t : trackers_) {
    predict(t, scan.time_ns);
    t.detected = false;
  }
  for (std::uint8_t layer = 0; layer < kLayers; ++layer) {  // lowest usable layer first
    if (trackers_[0].detected && trackers_[1].detected) break;
    const std::size_t n = project_layer(scan, layer);
    if (n < static_cast<std::size_t>(params_.min_points)) continue;
    std::size_t seed = 0;
    if (!find_seed(n, seed)) continue;
    for (const Side side : {Side::left, Side::right}) {
      Tracker& t = trackers_[side == Side::left ? 0 : 1];
      if (t.detected) continue;
      std::array<Break, kMaxBreaks> breaks{};
      const std::size_t count = grow(n, seed, side, breaks);
      if (count == 0) continue;
      // The first break the road does not resume after is the edge (the others were obstacles
      // or holes on the road), unless it is implausibly far from the tracked edge and another
      // lies near it (the paper's use of the filter's prior).
      std::size_t pick = 0;
      while (pick + 1 < count && breaks[pick].resumed) ++pick;
      if (t.last_detect_ns >= 0 &&
          std::fabs(breaks[pick].distance_m - t.pos_m) > params_.allowed_variation_m) {
        for (std::size_t k = 0; k < count; ++k) {
          if (std::fabs(breaks[k].distance_m - t.pos_m) <= params_.allowed_variation_m) {
            pick = k;
            break;
          }
        }
      }
      const Break chosen_break = breaks[pick];
      const double chosen = chosen_break.distance_m;
      t.forward_m = chosen_break.forward_m;
      t.measured_m = chosen;
      // Gate the measurement on the track: a verge at road level for a stretch is seen late
      // now and then, and one such scan must not drag the edge out. Persistent disagreement is
      // a real change (the road widens): the track restarts at the measurement.
      const double gate = std::max(
          params_.gate_m, 3.0 * std::sqrt(t.p00_m2 + params_.kf_r_pos_m * params_.kf_r_pos_m));
      // Only disagreement that agrees with itself is a new edge: gated-out measurements that
      // scatter (grass at road level read late, a break on a bin) must not restart the track.
      const bool agrees = t.rejected > 0 && std::fabs(chosen - t.rejected_m) <= params_.gate_m;
      const bool restart =
          t.last_detect_ns < 0 || (agrees && t.rejected >= params_.reacquire_scans);
      if (!restart && std::fabs(chosen - t.pos_m) > gate) {
        t.rejected = agrees ? t.rejected + 1 : 1;
        t.rejected_m = chosen;
        continue;
      }
      t.rejected = 0;
      if (restart) {  // first sight, or a track lost to persistent disagreement
        t.pos_m = chosen;
        t.vel_mps = 0;
        t.p00_m2 = params_.kf_r_pos_m * params_.kf_r_pos_m;
        t.p01_m2ps = 0;
      } else {
        update(t, chosen);
      }
      t.detected = true;
      t.last_detect_ns = scan.time_ns;
      t.layer = layer;
    }
  }
  last_scan_ns_ = scan.time_ns;
  RoadEdges out;
  out.time_ns = scan.time_ns;
  out.left = to_estimate(trackers_[0], scan.time_ns);
  out.right = to_estimate(trackers_[1], scan.time_ns);
  return out;
}

EdgeEstimate RoadEdgeDetector::to_estimate(const Tracker& t, std::int64_t now_ns) const noexcept {
  EdgeEstimate e;
  Tracker copy = t;
  predict(copy, now_ns);
  e.distance_m = std::max(0.0, copy.pos_m);
  e.sigma_m = std::sqrt(std::max(0.0, copy.p00_m2));
  e.lateral_velocity_mps = copy.vel_mps;
  e.detected_this_scan = t.detected && now_ns == last_scan_ns_;
  e.stale = t.last_detect_ns < 0 ||
            now_ns - t.last_detect_ns > static_cast<std::int64_t>(params_.stale_after_s * 1e9);
  e.layer = t.layer;
  e.forward_m = t.forward_m;
  e.measured_m = t.measured_m;
  return e;
}

RoadEdges RoadEdgeDetector::estimate(std::int64_t now_ns) const noexcept {
  RoadEdges out;
  out.time_ns = now_ns;
  out.left = to_estimate(trackers_[0], now_ns);
  out.right = to_estimate(trackers_[1], now_ns);
  return out;
}

}  // namespace fsae::estimation
