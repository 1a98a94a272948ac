#include "car/cycle/cycle_config.hpp"

namespace fsae::car {

const config::Section<CycleLimits>& cycle_limits_section() {
  using L = CycleLimits;
  using config::integer;
  using config::real;
  static const config::Section<L> section{
      "car.cycle",
      {// Each device's limit is several of its periods, so one late message is not a fault:
       // the MTK is set to 5 Hz, the Xsens to 100 Hz, the IBEO scans at 12.5 Hz and the
       // Arduino prints its status once a second (research/original-system.md §2.4).
       real("gps_stale_after_s", &L::gps_stale_after_s, "s", 0.05, 10, 1.0,
            "GPS link stale after this long without an epoch (supervision brakes)"),
       real("imu_stale_after_s", &L::imu_stale_after_s, "s", 0.005, 5, 0.1,
            "IMU link stale after this long without a sample"),
       real("lidar_stale_after_s", &L::lidar_stale_after_s, "s", 0.05, 10, 0.5,
            "Lidar link stale after this long without a scan"),
       real("lowlevel_stale_after_s", &L::lowlevel_stale_after_s, "s", 0.5, 30, 2.5,
            "Low-level board stale after this long without a status block"),
       // The watchdog writes its status at 200 Hz (safety/watchdog): 20 of its cycles.
       real("watchdog_status_max_age_s", &L::watchdog_status_max_age_s, "s", 0.001, 1, 0.1,
            "A watchdog status older than this does not allow driving"),
       real("manual_command_max_age_s", &L::manual_command_max_age_s, "s", 0.01, 5, 0.25,
            "Manual drive brakes when the operator's newest command is older than this"),
       real("manual_steering_rate_per_s", &L::manual_steering_rate_per_s, "1/s", 0.1, 100, 2.0,
            "Manual steering follows the operator at most this fast (full scale per second)"),
       real("manual_throttle_rate_per_s", &L::manual_throttle_rate_per_s, "1/s", 0.1, 100, 1.0,
            "Manual throttle rises at most this fast (braking applies at once)"),
       // Issue 13 item 10: 4.4 m off a 3 m-wide track still counted a lap. The widest of our
       // tracks is 4 m: 2 m off the route is at its edge.
       real("max_cross_track_m", &L::max_cross_track_m, "m", 0.1, 50, 2.0,
            "Autonomous: further than this from the route stops the car (emergency)"),
       // bench_drive_main's figures (2026-12): cones stand 4.6 m apart, sightings beyond 15 m
       // carry 0.13 m per 0.5 deg of heading error.
       real("landmark_range_m", &L::landmark_range_m, "m", 1, 100, 15.0,
            "Record mode: lidar objects within this range are landmarks"),
       real("landmark_merge_m", &L::landmark_merge_m, "m", 0.05, 10, 1.0,
            "Record mode: sightings within this distance are one landmark"),
       integer("landmark_min_hits", &L::landmark_min_hits, "", 1, 1000, 3,
               "Record mode: a landmark is kept when seen in this many scans")}};
  return section;
}

CycleConfig default_cycle_config() {
  CycleConfig c;
  c.vehicle = config::vehicle_geometry_section().defaults();
  c.limits = cycle_limits_section().defaults();
  c.eskf = estimation::eskf_section().defaults();
  c.road_edges = estimation::road_edge_section().defaults();
  c.objects = estimation::object_section().defaults();
  c.control = control::default_control_params();
  c.lidar_layers = drivers::ibeo::make_layer_table(drivers::ibeo::ibeo_section().defaults());
  return c;
}

void bind_cycle_config(config::Loader& loader, CycleConfig& c) {
  loader.bind(config::vehicle_geometry_section(), c.vehicle);
  loader.bind(cycle_limits_section(), c.limits);
  loader.bind(estimation::eskf_section(), c.eskf);
  loader.bind(estimation::road_edge_section(), c.road_edges);
  loader.bind(estimation::object_section(), c.objects);
  control::bind_control_params(loader, c.control);
}

}  // namespace fsae::car
