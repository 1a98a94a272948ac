#pragma once
// Everything ControlCycle is built from: the estimators' and control's own sections, the
// vehicle's geometry (declared once, config/vehicle_geometry.hpp), the cycle's limits
// ([car.cycle]: device staleness, watchdog status age, manual drive, cross-track) and what the
// run knows about its devices (the lidar's layer table). Host side: built at start-up, from
// config (bind_cycle_config) or in code (default_cycle_config), then handed to the cycle.

#include <array>
#include <cstdint>
#include <optional>

#include "config/params.hpp"
#include "config/vehicle_geometry.hpp"
#include "control/control_params.hpp"
#include "drivers/ibeo/ibeo_params.hpp"
#include "estimation/eskf/eskf_params.hpp"
#include "estimation/frames/geo_frame.hpp"
#include "estimation/objects/dynamic_fence_posts.hpp"
#include "estimation/road_edges/road_edge_params.hpp"
#include "msg/vehicle_state.hpp"

namespace fsae::car {

// [car.cycle]: the limits the cycle judges its inputs by.
struct CycleLimits {
  // A device whose last message is older than this is stale (msg::DeviceHealth::stale) and
  // supervision brakes. Per msg::Device: gps, imu, lidar, lowlevel.
  double gps_stale_after_s;
  double imu_stale_after_s;
  double lidar_stale_after_s;
  double lowlevel_stale_after_s;
  // A watchdog status older than this (its stamp_ns to the cycle's now) does not allow driving.
  double watchdog_status_max_age_s;
  // Manual drive: a command older than this (sent_ns to now) brakes; the command is followed
  // at most this fast (full scale per second) except braking, which applies at once.
  double manual_command_max_age_s;
  double manual_steering_rate_per_s;
  double manual_throttle_rate_per_s;
  // Autonomous: further than this from the route is an emergency (the car stops).
  double max_cross_track_m;
  // Brake held while idle or stopped, normalised.
  double hold_brake_fraction;
  // Landmarks recorded with a map: sightings within this range, merged within merge_m, kept
  // when seen in min_hits scans.
  double landmark_range_m;
  double landmark_merge_m;
  int landmark_min_hits;
};

const config::Section<CycleLimits>& cycle_limits_section();

struct CycleConfig {
  std::int64_t period_ns = 10'000'000;  // the loop's period (the [loop] rate the caller runs)
  config::VehicleGeometry vehicle;
  CycleLimits limits;
  estimation::EskfParams eskf;
  estimation::RoadEdgeParams road_edges;
  estimation::ObjectParams objects;
  control::ControlParams control;
  // The lidar's beam elevations (drivers.ibeo), for the scan points.
  drivers::ibeo::LayerTable lidar_layers;
  // The run's frame for the estimate; unset: the first fix with a position sets it.
  std::optional<estimation::Geodetic> datum;
  // The IBEO's clock (UTC ns) at CLOCK_MONOTONIC 0, to place each sighting at its scan time;
  // unset: learned from the scans' arrival (a scan is sent as its rotation ends: the largest
  // end time minus arrival seen), so it is off by the transport delay only; before the first
  // scan, from an object list's arrival (early by a rotation, ~80 ms at 12.5 Hz).
  std::optional<std::int64_t> lidar_utc_at_zero_ns;
};

// Every declared default (the lidar's layers from drivers.ibeo's defaults).
[[nodiscard]] CycleConfig default_cycle_config();

// Writes the defaults into `c` and binds every section the cycle uses to it ([vehicle],
// [car.cycle], [estimation.eskf], [estimation.road_edges], [estimation.objects], [control.*]);
// `c` must outlive the loader. The caller sets period_ns, lidar_layers and datum itself.
void bind_cycle_config(config::Loader& loader, CycleConfig& c);

}  // namespace fsae::car
