#pragma once
// Pure figures from the simulator's truth rows: the true path driven while recording (what
// following the map means, as fsae-bench-drive measures it), the laps of an autonomous run
// and each lap's cross-track error, and the distance and time to a standstill.

#include <cstddef>
#include <vector>

#include "control/map/map_types.hpp"
#include "tests/mission/truth_tail.hpp"

namespace fsae::mission {

inline constexpr double kStandstillMps = 0.05;

// The rows' positions, one every spacing_m of travel (the bench keeps 0.2 m).
[[nodiscard]] std::vector<control::map::EnuPoint> thin_path(const std::vector<TruthSample>& rows,
                                                            double spacing_m);

struct Lap {
  std::size_t begin = 0, end = 0;  // rows [begin, end)
  double lap_s = 0;
};
// Splits rows into laps at each pass of `start` (the recording's first point): a pass is the
// closest approach within near_m after having been at least away_m from it. The first lap
// starts at the first row faster than kStandstillMps.
[[nodiscard]] std::vector<Lap> split_laps(const std::vector<TruthSample>& rows,
                                          control::map::EnuPoint start, double near_m,
                                          double away_m);

struct CrossTrack {
  double rms_m = 0, max_m = 0;
  std::size_t samples = 0;
};
// Against `path` (closed or open), over the rows of `lap` that move.
[[nodiscard]] CrossTrack cross_track(const std::vector<TruthSample>& rows, const Lap& lap,
                                     const std::vector<control::map::EnuPoint>& path, bool closed);

struct Stopping {
  bool reached = false;
  double to_standstill_s = 0, distance_m = 0;
};
// From the first row at or after event_time_s to the first row slower than kStandstillMps.
[[nodiscard]] Stopping stopping(const std::vector<TruthSample>& rows, double event_time_s);

}  // namespace fsae::mission
