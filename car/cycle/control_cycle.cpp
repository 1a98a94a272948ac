#include "car/cycle/control_cycle.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "car/adapt/actuator.hpp"
#include "car/adapt/control_input.hpp"
#include "car/adapt/gps_input.hpp"
#include "car/adapt/safety_gate.hpp"
#include "car/adapt/sensor_inputs.hpp"
#include "car/cycle/cycle_state.hpp"
#include "estimation/angles.hpp"

namespace fsae::car {
namespace {

std::int64_t to_ns(double s) {
  return static_cast<std::int64_t>(std::llround(s * 1e9));
}

// The ESKF, control and objects take their geometry from [vehicle] (declared once).
CycleConfig with_geometry(CycleConfig c) {
  config::check_vehicle_geometry(c.vehicle);
  c.eskf.wheelbase_m = c.vehicle.wheelbase_m;
  c.eskf.antenna_from_rear_axle_m = c.vehicle.antenna_from_rear_axle_m();
  c.control.stanley.wheelbase_m = c.vehicle.wheelbase_m;
  c.control.stanley.front_axle_m = c.vehicle.front_axle_from_antenna_m();
  c.control.lqr.wheelbase_m = c.vehicle.wheelbase_m;
  c.control.lqr.cg_to_front_m = c.vehicle.cg_to_front_m;
  c.control.lqr.cg_from_antenna_m = -c.vehicle.antenna_x_m;
  c.objects.lidar_forward_m = c.vehicle.lidar_from_antenna_x_m();
  c.objects.lidar_left_m = c.vehicle.lidar_from_antenna_y_m();
  return c;
}

control::ControlConfig make_control(const CycleConfig& c) {
  control::ControlConfig out;
  if (const control::map::Status s = control::make_control_config(c.control, out); !s.ok()) {
    throw std::invalid_argument(s.error);
  }
  return out;
}

// Devices as scans are the largest messages: the IBEO Lux sends at most a few thousand points.
constexpr std::size_t kMaxScanPoints = 8192;
constexpr std::size_t kMaxObjectPoints = 4096;
constexpr std::size_t kMaxSightings = 256;

// The car's signed distance (+ left) from the path it should be on: the map's chords around the
// waypoint it heads for and, until it is past the first, the lead-in from where the run
// started. Control's own cross-track is its controller's term (at the front axle).
double route_offset_m(const msg::Map& m, const control::trajectory::ProgressState& s,
                      const msg::EnuPoint& p) noexcept {
  const std::size_t n = m.waypoint_count;
  if (n == 0) return 0;
  double best = std::numeric_limits<double>::infinity(), signed_best = 0;
  const auto consider = [&](const msg::EnuPoint& a, const msg::EnuPoint& b) {
    const double de = b.east_m - a.east_m, dn = b.north_m - a.north_m;
    const double len2 = de * de + dn * dn;
    const double u =
        len2 < 1e-12
            ? 0.0
            : std::clamp(((p.east_m - a.east_m) * de + (p.north_m - a.north_m) * dn) / len2, 0.0,
                         1.0);
    const double ee = p.east_m - (a.east_m + u * de), en = p.north_m - (a.north_m + u * dn);
    const double d = std::hypot(ee, en);
    if (d < best) best = d, signed_best = (de * en - dn * ee) >= 0 ? d : -d;
  };
  if (s.laps == 0 && s.next <= s.first + 1 && s.first < n)
    consider(s.start, m.waypoints[s.first].pos);
  // The chords within kRouteWindowM of the waypoint the car heads for, behind and ahead: the
  // progress tracker counts a waypoint reached within its radius, so on a closed map whose
  // last waypoint lies near the first, `next` can be two short chords past the one the car is
  // still on. A window of chord counts would miss it; a window of length does not.
  constexpr double kRouteWindowM = 15.0;
  const auto ni = static_cast<long>(n);
  const auto chord = [&](long j) {  // chord (j - 1, j), or false off an open map's ends
    if (m.closed) {
      j = ((j % ni) + ni) % ni;
    } else if (j < 1 || j >= ni) {
      return false;
    }
    const msg::EnuPoint& a = m.waypoints[static_cast<std::size_t>((j - 1 + ni) % ni)].pos;
    const msg::EnuPoint& b = m.waypoints[static_cast<std::size_t>(j)].pos;
    consider(a, b);
    return true;
  };
  const auto length = [&](long j) {
    const long k = ((j % ni) + ni) % ni, i = (k - 1 + ni) % ni;
    const msg::EnuPoint& a = m.waypoints[static_cast<std::size_t>(i)].pos;
    const msg::EnuPoint& b = m.waypoints[static_cast<std::size_t>(k)].pos;
    return std::hypot(b.east_m - a.east_m, b.north_m - a.north_m);
  };
  const long next = static_cast<long>(s.next);
  double behind = 0, ahead = 0;
  for (long j = next; j > next - ni && behind < kRouteWindowM && chord(j); --j) behind += length(j);
  for (long j = next + 1; j < next + ni && ahead < kRouteWindowM && chord(j); ++j)
    ahead += length(j);
  return std::isfinite(best) ? signed_best : 0;
}

}  // namespace

ControlCycle::Impl::Impl(const CycleConfig& c)
    : cfg(with_geometry(c)),
      control_config(make_control(cfg)),
      watchdog_max_age_ns(to_ns(cfg.limits.watchdog_status_max_age_s)),
      manual_max_age_ns(to_ns(cfg.limits.manual_command_max_age_s)),
      eskf(cfg.eskf),
      edges(cfg.road_edges),
      posts(cfg.objects),
      recorder(cfg.control.recording),
      scan_points(kMaxScanPoints),
      object_points(kMaxObjectPoints),
      seen(kMaxSightings),
      landmarks(msg::kMaxDetectedPosts),
      slots{std::make_unique<control::PreparedMap>(), std::make_unique<control::PreparedMap>()},
      empty_map(std::make_unique<control::PreparedMap>()),
      recorded(std::make_unique<msg::Map>()),
      utc_at_zero_ns(cfg.lidar_utc_at_zero_ns) {
  if (cfg.period_ns <= 0) throw std::invalid_argument("car.cycle: period_ns must be positive");
  stale_after_ns = {to_ns(cfg.limits.gps_stale_after_s), to_ns(cfg.limits.imu_stale_after_s),
                    to_ns(cfg.limits.lidar_stale_after_s),
                    to_ns(cfg.limits.lowlevel_stale_after_s)};
  if (cfg.datum) run_frame.emplace(*cfg.datum);
  control_out.nearest_fence_m = std::numeric_limits<double>::infinity();
}

ControlCycle::ControlCycle(const CycleConfig& config) : impl_(std::make_unique<Impl>(config)) {}
ControlCycle::~ControlCycle() = default;

void ControlCycle::Impl::on_gps(const drivers::nmea::GpsEpoch& epoch) noexcept {
  if (!run_frame) {
    if (!epoch.has_position) return;  // no frame to put it in yet
    const estimation::Geodetic g = adapt::geodetic_of(epoch);
    if (std::fabs(g.lat_deg) > 90 || std::fabs(g.lon_deg) > 180) return;
    run_frame.emplace(g);
  }
  // The steering feedback is not calibrated to radians yet: 0 (the ESKF does not use it).
  eskf.on_gps(adapt::to_gps_input(epoch, *run_frame));
  newest_gps_read_ns = std::max(newest_gps_read_ns, epoch.first_read_ns);
}

void ControlCycle::Impl::on_imu(const drivers::xsens::XsensData& data) noexcept {
  estimation::ImuInput in;
  if (!adapt::to_imu_input(data, in)) return;
  eskf.on_imu(in);
  last_imu = in;
  newest_imu_read_ns = std::max(newest_imu_read_ns, data.rx_time_ns);
}

void ControlCycle::Impl::on_scan(const drivers::ibeo::IbeoScan& scan) noexcept {
  scan_point_count = adapt::to_lidar_points(scan, cfg.lidar_layers, scan_points);
  estimation::RoadScanInput in;
  in.time_ns = scan.rx_time_ns;
  in.vehicle_roll_rad = last_imu.roll_rad;
  in.vehicle_pitch_rad = last_imu.pitch_rad;
  in.points = {scan_points.data(), scan_point_count};
  road_edges = edges.on_scan(in);
  ++scans_processed;
  // The IBEO sends a scan when its rotation ends: its end time minus its arrival is the clocks'
  // offset less the transport delay; the largest seen is the closest.
  if (!cfg.lidar_utc_at_zero_ns && scan.end_time_unix_ns != 0) {
    const std::int64_t guess = scan.end_time_unix_ns - scan.rx_time_ns;
    utc_at_zero_ns = std::max(utc_at_zero_ns.value_or(guess), guess);
    clock_from_scans = true;
  }
}

std::int64_t ControlCycle::Impl::lidar_utc_at_zero(
    const drivers::ibeo::IbeoObjectList& l) noexcept {
  // Unset and no scan seen yet: from the list's arrival, early by the scan's rotation.
  const std::int64_t guess = l.scan_start_time_unix_ns - l.rx_time_ns;
  if (!cfg.lidar_utc_at_zero_ns && !clock_from_scans) {
    utc_at_zero_ns = std::max(utc_at_zero_ns.value_or(guess), guess);
  }
  return *utc_at_zero_ns;
}

void ControlCycle::Impl::on_objects(const drivers::ibeo::IbeoObjectList& list) noexcept {
  const std::int64_t t = list.rx_time_ns;
  const std::int64_t utc0 = lidar_utc_at_zero(list);
  const estimation::NavEstimate e = eskf.estimate(t);
  if (mode == msg::CarMode::record) {
    record_sighting(list);
    return;
  }
  const std::size_t n_points = adapt::to_object_points(list, object_points);
  if (!e.not_initialised) {
    posts.on_objects(t, {e.east_m, e.north_m, e.heading_rad}, {object_points.data(), n_points});
  }
  const control::PreparedMap& m = active_map();
  if (!frames || m.map.detected_count == 0 || e.stale()) return;
  const adapt::SightingPose p = adapt::pose_at_sighting(e, *frames, list, utc0);
  const std::size_t n =
      adapt::place_objects(list, p, cfg.vehicle.lidar_from_antenna_x_m(),
                           cfg.vehicle.lidar_from_antenna_y_m(), cfg.limits.landmark_range_m, seen);
  (void)control::localisation::landmark_offset_update(
      cfg.control.landmarks, offset, m.map.detected(), {seen.data(), n}, e.pos_sigma_m, t);
}

void ControlCycle::Impl::feed_in_time_order(const CycleInputs& in) noexcept {
  // The recorded order: by read time, ties as a harness ticks them (GPS, IMU, scans, objects),
  // so a replay and the benchmarks feed the filters exactly as the readers delivered.
  std::size_t g = 0, i = 0, s = 0, o = 0;
  constexpr std::int64_t kNone = std::numeric_limits<std::int64_t>::max();
  for (;;) {
    const std::int64_t tg = g < in.gps.size() ? in.gps[g].rx_time_ns : kNone;
    const std::int64_t ti = i < in.imu.size() ? in.imu[i].rx_time_ns : kNone;
    const std::int64_t ts = s < in.scans.size() ? in.scans[s].rx_time_ns : kNone;
    const std::int64_t to = o < in.objects.size() ? in.objects[o].rx_time_ns : kNone;
    const std::int64_t t = std::min({tg, ti, ts, to});
    if (t == kNone) break;
    if (tg == t) {
      on_gps(in.gps[g++]);
    } else if (ti == t) {
      on_imu(in.imu[i++]);
    } else if (ts == t) {
      on_scan(in.scans[s++]);
    } else {
      on_objects(in.objects[o++]);
    }
  }
}

void ControlCycle::Impl::judge_devices(std::int64_t now_ns, const CycleInputs& in) noexcept {
  const auto newest = [](auto span, std::int64_t& at) {
    for (const auto& m : span) at = std::max(at, m.rx_time_ns);
    return !span.empty();
  };
  std::array<bool, msg::kDeviceCount> got{};
  got[0] = newest(in.gps, last_message_ns[0]);
  got[1] = newest(in.imu, last_message_ns[1]);
  got[2] = newest(in.scans, last_message_ns[2]);
  got[3] = newest(in.lowlevel_status, last_message_ns[3]);
  for (std::size_t d = 0; d < msg::kDeviceCount; ++d) {
    seen_message[d] = seen_message[d] || got[d];
    const msg::DeviceHealth link = in.links[d];
    if (link != msg::DeviceHealth::streaming) {
      health[d] = link;  // absent, starting, lost (or a reader's own stale verdict)
      streaming_since_ns[d] = now_ns;
      continue;
    }
    // Age from the newest message, or from when the link came up if none came since.
    const std::int64_t from = seen_message[d] ? std::max(last_message_ns[d], streaming_since_ns[d])
                                              : streaming_since_ns[d];
    health[d] =
        now_ns - from > stale_after_ns[d] ? msg::DeviceHealth::stale : msg::DeviceHealth::streaming;
  }
}

bool ControlCycle::Impl::degraded() const noexcept {
  return std::any_of(health.begin(), health.end(), [](msg::DeviceHealth h) {
    return h == msg::DeviceHealth::stale || h == msg::DeviceHealth::lost;
  });
}

void ControlCycle::Impl::fill_state(std::int64_t now_ns, const estimation::NavEstimate& e,
                                    CycleOutputs& out) noexcept {
  msg::VehicleState& v = out.state;
  const control::ControlOutput& c = control_out;
  v = {};
  v.version = msg::VehicleState::kVersion;
  v.cycle = cycle;
  v.stamp_ns = now_ns;
  const control::Estimate ce = frames
                                   ? adapt::to_control_estimate(e, *frames, offset.offset, now_ns)
                                   : adapt::to_control_estimate(e, now_ns);
  v.east_m = ce.position.east_m;
  v.north_m = ce.position.north_m;
  if (run_frame) {
    const estimation::Geodetic g = run_frame->to_geodetic({e.east_m, e.north_m, 0});
    v.lat_deg = g.lat_deg;
    v.lon_deg = g.lon_deg;
  }
  v.heading_rad = e.heading_rad;
  v.speed_mps = e.speed_mps;
  v.yaw_rate_radps = e.yaw_rate_radps;
  v.pos_sigma_m = e.pos_sigma_m;
  v.cross_track_m = route_offset_m;
  v.heading_error_rad = out.heading_error_rad;
  v.desired_speed_mps = c.desired_speed_mps;
  v.nearest_fence_m = c.nearest_fence_m;
  v.left_edge_m = road_edges.left.stale ? -1.0 : road_edges.left.distance_m;
  v.right_edge_m = road_edges.right.stale ? -1.0 : road_edges.right.distance_m;
  v.steering = static_cast<float>(out.command.steer_cmd) / 127.0f;
  v.throttle = static_cast<float>(out.command.throttle_cmd) / 255.0f;
  v.brake = static_cast<float>(out.command.brake_cmd) / 255.0f;
  v.car_mode = static_cast<std::uint8_t>(mode);
  v.control_mode = static_cast<std::uint8_t>(c.mode);
  v.watchdog_state = in_fresh_status ? last_watchdog_state : 255;
  v.driving_allowed = gate.driving_allowed ? 1 : 0;
  v.emergency_reasons = out.emergency_code;
  v.causes_now = c.causes_now;
  v.next_waypoint = static_cast<std::uint32_t>(c.next_waypoint);
  v.laps = c.laps;
  v.waypoints =
      static_cast<std::uint32_t>(mode == msg::CarMode::record ? recorder.map().waypoint_count
                                                              : active_map().map.waypoint_count);
  const int a = active.load(std::memory_order_relaxed);
  v.map_generation = a >= 0 ? slot_generation[static_cast<std::size_t>(a)] : 0;
  v.estimate_stale = e.stale() ? 1 : 0;
  for (std::size_t d = 0; d < msg::kDeviceCount; ++d) {
    v.device_health[d] = static_cast<std::uint8_t>(health[d]);
  }
  // compute_ns and deadline_misses are the loop's: it has the clock.
}

void ControlCycle::step(std::int64_t now_ns, const CycleInputs& in, CycleOutputs& out) noexcept {
  Impl& m = *impl_;
  out.reply_count = 0;
  out.map_request_slot = -1;
  out.map_request_generation = 0;
  out.recording_ready = false;
  double dt_s = 0;
  if (m.has_time && now_ns > m.last_now_ns) {
    dt_s = std::min(0.1, static_cast<double>(now_ns - m.last_now_ns) * 1e-9);
  }
  m.has_time = true;
  m.last_now_ns = std::max(m.last_now_ns, now_ns);
  ++m.cycle;

  // Order: a map offered since the last cycle, the operator's commands, then the sensors in
  // their read order, so a command decides on what the car knew when it arrived.
  m.held_seen = m.recording_held.load(std::memory_order_acquire);
  out.recording_held_seen = m.held_seen;
  m.take_offered_map(now_ns, out);
  m.gate = adapt::to_safety_gate(in.safety.have, in.safety.status, now_ns, m.watchdog_max_age_ns);
  m.in_fresh_status = in.safety.have && now_ns - in.safety.status.stamp_ns <= m.watchdog_max_age_ns;
  m.last_watchdog_state = in.safety.status.state;
  m.judge_devices(now_ns, in);
  m.handle_commands(now_ns, in, out);
  m.feed_in_time_order(in);
  m.posts.age_out(now_ns);
  const estimation::NavEstimate e = m.eskf.estimate(now_ns);
  m.estimate = e;
  if (m.mode == msg::CarMode::record) m.record(e);

  control::ControlInput ci;
  ci.now_ns = now_ns;
  ci.estimate = m.frames ? adapt::to_control_estimate(e, *m.frames, m.offset.offset, now_ns)
                         : adapt::to_control_estimate(e, now_ns);
  ci.estimate.position_sigma_m = e.pos_sigma_m;
  const auto lost = [&](msg::Device d) {
    const msg::DeviceHealth h = m.health[static_cast<std::size_t>(d)];
    return h == msg::DeviceHealth::stale || h == msg::DeviceHealth::lost;
  };
  ci.sensors = adapt::to_sensor_health(e, lost(msg::Device::lowlevel));
  ci.gate = m.gate;
  ci.engage = m.mode == msg::CarMode::autonomous && !m.run_done && m.cycle_reasons == 0;
  m.control_out = control::control_step(m.control_config, m.active_map(), m.control_state, ci);
  const control::ControlOutput& co = m.control_out;
  if (m.mode == msg::CarMode::autonomous && (co.laps >= m.laps_target || co.finished)) {
    m.run_done = true;
  }

  // The cycle's own supervision: a degraded device while driving, or the car off its route.
  const bool driving = m.mode == msg::CarMode::autonomous || m.mode == msg::CarMode::manual;
  if (driving && m.degraded()) m.cycle_reasons |= emergency_device_degraded;
  // The car's own offset from the route's curve (control's cross-track is its controller's
  // term, measured at the front axle or from a spline that starts at the car).
  m.route_offset_m = 0;
  out.cross_track_m = std::numeric_limits<double>::quiet_NaN();
  out.heading_error_rad = std::numeric_limits<double>::quiet_NaN();
  if (co.mode == control::ControlMode::following || co.mode == control::ControlMode::stopping) {
    m.route_offset_m =
        route_offset_m(m.active_map().map, m.control_state.progress, ci.estimate.position);
    out.cross_track_m = m.route_offset_m;
    out.heading_error_rad = estimation::angle_diff(co.bearing_rad, ci.estimate.heading_rad);
  }
  if (m.mode == msg::CarMode::autonomous && co.mode == control::ControlMode::following &&
      std::fabs(m.route_offset_m) > m.cfg.limits.max_cross_track_m) {
    m.cycle_reasons |= emergency_cross_track;
  }

  control::ActuatorCommand cmd = co.command;
  if (m.mode == msg::CarMode::record) cmd = {};  // a person drives; nothing is commanded
  if (m.mode == msg::CarMode::manual) m.manual_command(now_ns, dt_s, cmd);
  if (driving) {
    // Default-deny: without a fresh Driving status, no throttle and no new steering.
    if (m.gate.driving_allowed && m.cycle_reasons == 0) {
      m.gated_steering = cmd.steering;
    } else {
      cmd.throttle = 0;
      cmd.steering = m.gated_steering;
      cmd.brake = std::max(cmd.brake, m.control_config.hold_brake_fraction);
    }
    if (m.cycle_reasons != 0) cmd.brake = 1.0;
  }
  adapt::to_raw_command(cmd, out.command);
  out.command.cycle = m.cycle;
  out.command.release_ns = now_ns;
  out.command.issued_ns = now_ns;  // the loop restamps it when it pushes
  out.command.imu_read_ns = m.newest_imu_read_ns;
  out.command.gps_read_ns = m.newest_gps_read_ns;
  const std::uint32_t control_reasons = co.emergency_request ? co.emergency_reasons : 0;
  out.emergency_code = control_reasons | m.cycle_reasons;
  m.fill_state(now_ns, e, out);
}

const estimation::NavEstimate& ControlCycle::estimate() const noexcept {
  return impl_->estimate;
}
const estimation::RoadEdges& ControlCycle::road_edges() const noexcept {
  return impl_->road_edges;
}
std::uint64_t ControlCycle::scans_processed() const noexcept {
  return impl_->scans_processed;
}
std::span<const estimation::LidarScanPoint> ControlCycle::last_scan_points() const noexcept {
  return {impl_->scan_points.data(), impl_->scan_point_count};
}
msg::EnuPoint ControlCycle::landmark_offset() const noexcept {
  return impl_->offset.offset;
}

}  // namespace fsae::car
