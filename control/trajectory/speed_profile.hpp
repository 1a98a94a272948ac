#pragma once
// Desired speed from the path ahead. At each waypoint the speed is the least of the top speed,
// the waypoint's own limit and sqrt(a_lat / curvature); a backward pass then lowers every
// waypoint to what a braking distance at the deceleration limit allows before each slower one,
// and before the end of an open map (speed 0 at the last waypoint). The original had a
// two-level rule on the steering command and no look-ahead (research/original-system.md §5.2).
// Computed once per map, off the loop; the loop reads it and adds the braking curve from the
// car to its next waypoint.

#include <array>
#include <cstddef>
#include <type_traits>

#include "control/map/map_types.hpp"

namespace fsae::control::trajectory {

struct SpeedConfig {
  double max_speed_mps;
  double lateral_accel_mps2;
  double decel_mps2;
  // Least desired speed while a run is under way, so the car reaches the last waypoint's
  // radius instead of stopping short of it.
  double creep_speed_mps;
  // Curvature at waypoint i from the circle through i - span, i, i + span: recorded waypoints
  // carry GPS noise, and a wider span averages it.
  int curvature_span;
};

struct SpeedProfile {
  std::size_t count = 0;
  std::array<double, map::kMaxWaypoints> speed_mps{};
  std::array<double, map::kMaxWaypoints> curvature_1pm{};
};
static_assert(std::is_trivially_copyable_v<SpeedProfile>);

void build_speed_profile(const map::Map& m, const SpeedConfig& c, SpeedProfile& out);

// Unsigned curvature of the circle through three points (0 when collinear or coincident).
[[nodiscard]] double menger_curvature_1pm(const map::EnuPoint& a, const map::EnuPoint& b,
                                          const map::EnuPoint& c);

// The speed the car should have now, `distance_to_next_m` before waypoint `next`.
[[nodiscard]] double desired_speed_mps(const SpeedProfile& p, const SpeedConfig& c,
                                       std::size_t next, double distance_to_next_m);

// The acceleration the profile plans `ahead_m` past the point `distance_to_next_m` before
// waypoint `next` (on the segment after `next` when that is past it), a = v dv/ds, for the
// loop's feed-forward. On a segment the profile speeds up over, the constant a that takes
// v_prev to v_next over its length; on a slower one, -decel_mps2 once the braking curve to
// v_next (the loop's desired speed) is below v_prev, 0 before; 0 where the braking curve is at
// or above top_mps (the loop's speed cap), on a level segment, and before the first waypoint of
// an open map (no segment leads to it).
[[nodiscard]] double planned_accel_mps2(const SpeedProfile& p, const map::Map& m, std::size_t next,
                                        double distance_to_next_m, double ahead_m,
                                        double decel_mps2, double top_mps) noexcept;

}  // namespace fsae::control::trajectory
