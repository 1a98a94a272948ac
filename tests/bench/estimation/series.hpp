#pragma once
// Error series for the estimation benchmark: RMS per speed bin, total RMS, and the
// high-frequency RMS (the error minus its centred moving mean, the part a filter can remove).

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace fsae::bench {

inline constexpr std::array<double, 8> kSpeedBinEdges = {0, 0.25, 1, 2, 3, 5, 8, 1e9};
inline constexpr std::size_t kSpeedBins = kSpeedBinEdges.size() - 1;

struct BinnedRms {
  std::array<double, kSpeedBins> sum2{};
  std::array<std::size_t, kSpeedBins> n{};
  void add(double speed_mps, double err) {
    for (std::size_t b = 0; b < kSpeedBins; ++b) {
      if (speed_mps >= kSpeedBinEdges[b] && speed_mps < kSpeedBinEdges[b + 1]) {
        sum2[b] += err * err;
        ++n[b];
        return;
      }
    }
  }
  [[nodiscard]] double rms(std::size_t b) const {
    return n[b] ? std::sqrt(sum2[b] / static_cast<double>(n[b])) : NAN;
  }
};

struct Sample2 {
  double t_s, e, n;
};

// Positions for the paper's Figure 13 (ENU, m): the truth, our filter, the paper's (NaN before
// each is initialised), and each GPS fix with the truth at its epoch.
struct TrackRow {
  double t_s, true_e, true_n, ours_e, ours_n, paper_e, paper_n;
};
struct GpsRow {
  double t_s, gps_e, gps_n, true_e, true_n;
};

// RMS of the 2-D error, and of the error minus its centred moving mean over window_s.
struct PositionFigures {
  double total_rms = 0, hf_rms = 0, lf_rms = 0;
};

inline PositionFigures position_figures(const std::vector<Sample2>& s, double window_s) {
  PositionFigures f;
  if (s.empty()) return f;
  std::vector<double> pe(s.size() + 1, 0), pn(s.size() + 1, 0);
  for (std::size_t i = 0; i < s.size(); ++i) pe[i + 1] = pe[i] + s[i].e, pn[i + 1] = pn[i] + s[i].n;
  double tot = 0, hf = 0, lf = 0;
  std::size_t lo = 0, hi = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    while (s[lo].t_s < s[i].t_s - window_s / 2) ++lo;
    while (hi < s.size() && s[hi].t_s <= s[i].t_s + window_s / 2) ++hi;
    const double k = static_cast<double>(hi - lo);
    const double me = (pe[hi] - pe[lo]) / k, mn = (pn[hi] - pn[lo]) / k;
    tot += s[i].e * s[i].e + s[i].n * s[i].n;
    hf += (s[i].e - me) * (s[i].e - me) + (s[i].n - mn) * (s[i].n - mn);
    lf += me * me + mn * mn;
  }
  const double m = static_cast<double>(s.size());
  f.total_rms = std::sqrt(tot / m);
  f.hf_rms = std::sqrt(hf / m);
  f.lf_rms = std::sqrt(lf / m);
  return f;
}

// Mean distance of the error from its own mean: the paper's "mean deviation from the average
// position" of its GPS (1.5 m over a 40 minute test).
inline double mean_deviation_from_mean(const std::vector<Sample2>& s) {
  if (s.empty()) return NAN;
  double me = 0, mn = 0;
  for (const Sample2& x : s) me += x.e, mn += x.n;
  me /= static_cast<double>(s.size()), mn /= static_cast<double>(s.size());
  double d = 0;
  for (const Sample2& x : s) d += std::hypot(x.e - me, x.n - mn);
  return d / static_cast<double>(s.size());
}

inline double percentile(std::vector<double> v, double p) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const auto i =
      static_cast<std::size_t>(std::clamp(p, 0.0, 1.0) * static_cast<double>(v.size() - 1));
  return v[i];
}

struct MeanSd {
  double mean = NAN, sd = NAN;
  std::size_t n = 0;
};
inline MeanSd mean_sd(const std::vector<double>& v) {
  MeanSd r;
  r.n = v.size();
  if (v.empty()) return r;
  double s = 0, s2 = 0;
  for (const double x : v) s += x, s2 += x * x;
  r.mean = s / static_cast<double>(v.size());
  r.sd = std::sqrt(std::max(0.0, s2 / static_cast<double>(v.size()) - r.mean * r.mean));
  return r;
}

}  // namespace fsae::bench
