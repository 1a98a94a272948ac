#pragma once
// Where a road's cross profile ends, as a change point: the split of a run of profile points
// (ordered outwards) into an inner and an outer part, each a straight line with its own
// residual variance, that is the most likely under Gaussian residuals, i.e. that minimises
// n_in log s_in^2 + n_out log s_out^2. A per-point threshold sees a verge only once it has
// risen clear of the road's line; the likelihood also uses how the scatter changes (grass is
// rough, asphalt is not) and a small level shift held over many points (a verge a few
// millimetres below the road), so it puts the edge where the surface changes, not where the
// change first exceeds a limit. O(n) with running sums.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

#include "estimation/road_edges/line_fit.hpp"

namespace fsae::estimation {

inline constexpr std::size_t kMaxChangePointRun = 96;

// x: outward lateral distance, y: height, n <= kMaxChangePointRun points in scan order.
// Splits are tried at k in [k_min, k_max] (the outer part starts at k), keeping at least
// min_part points on each side. sigma_floor_m bounds each part's residual RMS from below (the
// sensor's height noise), so a perfect line does not win by a vanishing variance. Returns n
// when no split is allowed.
inline std::size_t most_likely_split(const std::array<double, kMaxChangePointRun>& x,
                                     const std::array<double, kMaxChangePointRun>& y, std::size_t n,
                                     std::size_t k_min, std::size_t k_max, std::size_t min_part,
                                     double sigma_floor_m) noexcept {
  k_min = std::max(k_min, min_part);
  if (n < min_part) return n;
  k_max = std::min(k_max, n - min_part);
  if (k_min > k_max) return n;
  // Suffix fits: outer[k] is the line through points k..n-1.
  std::array<LineFit, kMaxChangePointRun + 1> outer{};
  for (std::size_t k = n; k-- > 0;) {
    outer[k] = outer[k + 1];
    outer[k].add(x[k], y[k]);
  }
  const double floor2 = sigma_floor_m * sigma_floor_m;
  const auto part_cost = [floor2](const LineFit& f) {
    const double s = f.residual_rms();
    return static_cast<double>(f.count()) * std::log(std::max(s * s, floor2));
  };
  LineFit inner;
  for (std::size_t k = 0; k < k_min; ++k) inner.add(x[k], y[k]);
  std::size_t best_k = n;
  double best = 0;
  for (std::size_t k = k_min; k <= k_max; ++k) {
    const double c = part_cost(inner) + part_cost(outer[k]);  // -2 log L, up to a constant
    if (best_k == n || c < best) best = c, best_k = k;
    inner.add(x[k], y[k]);
  }
  return best_k;
}

}  // namespace fsae::estimation
