#pragma once
// The map-relative position correction from landmarks (cones, posts) recorded with the map.
// A map recorded with a consumer GPS holds the GPS error of the recording; driven later, the
// fused position carries the error of that moment, which has drifted (the simulator's bias is
// Gauss-Markov with a 120 s correlation time; a real receiver's drifts alike). Following the
// map then puts the car off the recorded path by the drift. The landmarks recorded in the
// same frame as the waypoints (the map's detected posts) are seen again by the lidar: their
// recorded position minus where the current fused pose puts them measures the drift, and
// adding the estimated drift to the fused position puts the car back into the map's frame.
// This is the paper's own answer (§3: the lidar keeps the car where the GPS cannot), with
// landmarks instead of road edges, which the paper loop's painted lines do not give.
//
// Per axis a scalar Kalman filter: the offset drifts as the difference of two GPS errors, so
// its variance grows by 2 sigma^2 / drift_time_s per second (sigma: the estimator's own
// position sigma now, so with RTK it hardly moves and the lidar's errors are not let in) up to
// 2 sigma^2; each scan's matched sightings (nearest landmark within gate_m of where the
// corrected pose puts them) are one measurement of sighting_sigma_m^2 / n. The offset is kept
// within three sigma of that difference. Pure, allocation-free, time passed in.

#include <cstdint>
#include <span>

#include "control/map/map_types.hpp"

namespace fsae::control::localisation {

struct LandmarkOffsetConfig {
  double gate_m;            // a sighting further than this from every landmark is not matched
  double sighting_sigma_m;  // one sighting's position error (lidar, heading, timing)
  double drift_time_s;      // correlation time of the GPS error the offset follows
  double max_offset_m;      // a larger measured offset is refused (a wrong landmark map)
};

struct LandmarkOffsetState {
  map::EnuPoint offset{};    // add to the fused position to get the map-frame position
  double variance_m2 = 0.0;  // per axis
  std::int64_t last_ns = -1;
  std::uint64_t matched = 0;    // sightings matched to a landmark
  std::uint64_t unmatched = 0;  // sightings with no landmark within the gate
  std::uint64_t refused = 0;    // scans whose measurement exceeded max_offset_m
};

// `seen`: one scan's landmarks in the map frame as the uncorrected fused pose places them;
// `gps_sigma_m`: the estimator's position sigma now. Returns how many were matched.
std::size_t landmark_offset_update(const LandmarkOffsetConfig& c, LandmarkOffsetState& s,
                                   std::span<const map::EnuPoint> landmarks,
                                   std::span<const map::EnuPoint> seen, double gps_sigma_m,
                                   std::int64_t now_ns);

}  // namespace fsae::control::localisation
