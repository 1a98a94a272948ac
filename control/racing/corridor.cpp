#include "control/racing/corridor.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace fsae::control::racing {
namespace {

void check_points(const TrackInput& t) {
  const auto& p = t.points;
  if (p.size() < 3) {
    throw std::invalid_argument("track: " + std::to_string(p.size()) +
                                " centre-line point(s); a line needs at least 3");
  }
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!std::isfinite(p[i].east_m) || !std::isfinite(p[i].north_m) ||
        !std::isfinite(p[i].left_m) || !std::isfinite(p[i].right_m)) {
      throw std::invalid_argument("track: point " + std::to_string(i) +
                                  " has a non-finite coordinate or width");
    }
  }
  const std::size_t segments = t.closed ? p.size() : p.size() - 1;
  for (std::size_t i = 0; i < segments; ++i) {
    const auto& a = p[i];
    const auto& b = p[(i + 1) % p.size()];
    if (std::hypot(b.east_m - a.east_m, b.north_m - a.north_m) < 1e-6) {
      throw std::invalid_argument("track: point " + std::to_string((i + 1) % p.size()) +
                                  " repeats point " + std::to_string(i));
    }
  }
}

}  // namespace

Corridor make_corridor(const TrackInput& t, double spacing_m, double half_car_width_m,
                       double edge_margin_m) {
  check_points(t);
  if (!(spacing_m > 0) || !(half_car_width_m >= 0) || !(edge_margin_m >= 0)) {
    throw std::invalid_argument("corridor: spacing must be > 0, car width and margin >= 0");
  }
  const auto& p = t.points;
  const std::size_t n_in = p.size();
  const std::size_t segments = t.closed ? n_in : n_in - 1;
  std::vector<double> station(segments + 1, 0.0);
  for (std::size_t i = 0; i < segments; ++i) {
    const auto& a = p[i];
    const auto& b = p[(i + 1) % n_in];
    station[i + 1] = station[i] + std::hypot(b.east_m - a.east_m, b.north_m - a.north_m);
  }
  Corridor c;
  c.closed = t.closed;
  c.centre_length_m = station.back();
  const double inset_m = half_car_width_m + edge_margin_m;
  for (std::size_t i = 0; i < n_in; ++i) {
    if (p[i].left_m + p[i].right_m < 2.0 * inset_m && (t.closed || i + 1 < n_in)) {
      std::ostringstream s;
      s << "track: point " << i << " (E " << p[i].east_m << ", N " << p[i].north_m << "): road "
        << p[i].left_m << " m left + " << p[i].right_m
        << " m right is narrower than the car plus margins (" << 2.0 * inset_m
        << " m: half the car's width " << half_car_width_m << " m and margin " << edge_margin_m
        << " m each side)";
      throw std::invalid_argument(s.str());
    }
  }

  // Even spacing: a closed lap divides its length exactly; an open line keeps both ends.
  const double length = c.centre_length_m;
  const auto count = static_cast<std::size_t>(std::max(3.0, std::round(length / spacing_m)));
  const std::size_t n = t.closed ? count : count + 1;
  const double step = length / static_cast<double>(count);
  c.points.resize(n);
  std::size_t seg = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double s = std::min(static_cast<double>(k) * step, length);
    while (seg + 1 < segments && station[seg + 1] <= s) ++seg;
    const auto& a = p[seg];
    const auto& b = p[(seg + 1) % n_in];
    const double u = (s - station[seg]) / (station[seg + 1] - station[seg]);
    auto& q = c.points[k];
    q.east_m = a.east_m + u * (b.east_m - a.east_m);
    q.north_m = a.north_m + u * (b.north_m - a.north_m);
    q.station_m = s;
    q.source_point = seg;
    q.min_offset_m = -(a.right_m - inset_m);
    q.max_offset_m = a.left_m - inset_m;
  }
  // Normals from the neighbours (central differences; one-sided at an open line's ends).
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t prev = k > 0 ? k - 1 : (t.closed ? n - 1 : 0);
    const std::size_t next = k + 1 < n ? k + 1 : (t.closed ? 0 : n - 1);
    const double dx = c.points[next].east_m - c.points[prev].east_m;
    const double dy = c.points[next].north_m - c.points[prev].north_m;
    const double len = std::hypot(dx, dy);
    c.points[k].normal_east = -dy / len;
    c.points[k].normal_north = dx / len;
  }
  return c;
}

double menger_curvature_1pm(double ax, double ay, double bx, double by, double cx,
                            double cy) noexcept {
  const double abx = bx - ax, aby = by - ay, bcx = cx - bx, bcy = cy - by;
  const double denom = std::hypot(abx, aby) * std::hypot(bcx, bcy) * std::hypot(cx - ax, cy - ay);
  // 2 * cross / the product of the triangle's sides.
  return denom > 0 ? 2.0 * (abx * bcy - aby * bcx) / denom : 0.0;
}

void polyline_curvature(const std::vector<double>& x, const std::vector<double>& y, bool closed,
                        std::vector<double>& kappa, std::vector<double>& ds) {
  const std::size_t n = x.size();
  kappa.assign(n, 0.0);
  ds.assign(closed ? n : n - 1, 0.0);
  for (std::size_t i = 0; i < ds.size(); ++i) {
    const std::size_t j = (i + 1) % n;
    ds[i] = std::hypot(x[j] - x[i], y[j] - y[i]);
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!closed && (i == 0 || i + 1 == n)) continue;
    const std::size_t a = (i + n - 1) % n, c = (i + 1) % n;
    kappa[i] = menger_curvature_1pm(x[a], y[a], x[i], y[i], x[c], y[c]);
  }
  if (!closed && n >= 3) {
    kappa[0] = kappa[1];
    kappa[n - 1] = kappa[n - 2];
  }
}

double squared_curvature_integral(const std::vector<double>& kappa, const std::vector<double>& ds) {
  double sum = 0;
  for (std::size_t i = 0; i < ds.size(); ++i) {
    const double k = 0.5 * (kappa[i] + kappa[(i + 1) % kappa.size()]);
    sum += k * k * ds[i];
  }
  return sum;
}

}  // namespace fsae::control::racing
