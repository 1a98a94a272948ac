#include "tests/mission/laps.hpp"

#include <cmath>

#include "tests/bench/drive/path_distance.hpp"

namespace fsae::mission {
namespace {

double dist(const TruthSample& a, control::map::EnuPoint b) {
  return std::hypot(a.east_m - b.east_m, a.north_m - b.north_m);
}

}  // namespace

std::vector<control::map::EnuPoint> thin_path(const std::vector<TruthSample>& rows,
                                              double spacing_m) {
  std::vector<control::map::EnuPoint> out;
  for (const TruthSample& r : rows) {
    if (out.empty() || dist(r, out.back()) >= spacing_m) out.push_back({r.east_m, r.north_m});
  }
  return out;
}

std::vector<Lap> split_laps(const std::vector<TruthSample>& rows, control::map::EnuPoint start,
                            double near_m, double away_m) {
  std::vector<Lap> laps;
  std::size_t i = 0;
  while (i < rows.size() && rows[i].speed_mps <= kStandstillMps) ++i;
  std::size_t begin = i;
  bool away = false;
  for (; i < rows.size(); ++i) {
    const double d = dist(rows[i], start);
    if (d >= away_m) away = true;
    // The closest approach, or the car stopping there (a run that ends at the start).
    const bool closest = i + 1 < rows.size() &&
                         (dist(rows[i + 1], start) > d || rows[i + 1].speed_mps <= kStandstillMps);
    if (away && d <= near_m && closest) {
      laps.push_back({begin, i + 1, rows[i].time_s - rows[begin].time_s});
      begin = i + 1;
      away = false;
    }
  }
  return laps;
}

CrossTrack cross_track(const std::vector<TruthSample>& rows, const Lap& lap,
                       const std::vector<control::map::EnuPoint>& path, bool closed) {
  CrossTrack x;
  double sum2 = 0;
  for (std::size_t i = lap.begin; i < lap.end && i < rows.size(); ++i) {
    if (rows[i].speed_mps <= kStandstillMps) continue;
    const double d = bench::distance_to_polyline(path, closed, {rows[i].east_m, rows[i].north_m});
    sum2 += d * d;
    x.max_m = std::max(x.max_m, d);
    ++x.samples;
  }
  if (x.samples > 0) x.rms_m = std::sqrt(sum2 / static_cast<double>(x.samples));
  return x;
}

Stopping stopping(const std::vector<TruthSample>& rows, double event_time_s) {
  Stopping s;
  const TruthSample* prev = nullptr;
  for (const TruthSample& r : rows) {
    if (r.time_s < event_time_s) continue;
    if (prev == nullptr) {
      prev = &r;
      if (r.speed_mps < kStandstillMps) {
        s.reached = true;
        return s;
      }
      continue;
    }
    s.distance_m += std::hypot(r.east_m - prev->east_m, r.north_m - prev->north_m);
    prev = &r;
    if (r.speed_mps < kStandstillMps) {
      s.reached = true;
      s.to_standstill_s = r.time_s - event_time_s;
      return s;
    }
  }
  return s;
}

}  // namespace fsae::mission
