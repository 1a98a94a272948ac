#include "tests/car/sim_drive.hpp"

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "drivers/lowlevel/lowlevel_encoder.hpp"
#include "drivers/xsens/xsens_params.hpp"
#include "sim/devices/lidar_raycast.hpp"

namespace fsae::bench {
namespace {

std::span<const std::uint8_t> bytes_of(const std::string& s) {
  return {reinterpret_cast<const std::uint8_t*>(s.data()), s.size()};
}

drivers::xsens::XsensParams imu_params() {
  return drivers::xsens::xsens_params().defaults();
}

}  // namespace

SimDrive::SimDrive(const sim::Scenario& scenario, SpeedSchedule schedule, bool with_lidar)
    : world_(scenario, sim::safety_hardware_section().defaults(), with_lidar),
      schedule_(std::move(schedule)),
      frame_({scenario.datum_lat_deg, scenario.datum_lon_deg, scenario.datum_alt_m}),
      setup_(drivers::xsens::make_device_setup(imu_params())),
      configurator_(setup_, drivers::xsens::make_timing(imu_params()), "imu"),
      xsens_(drivers::xsens::make_parser_config(imu_params())) {
  world_.power_on(0);
  configurator_.start(0);
}

double SimDrive::target_speed(double t_s) const {
  double v = 0;
  for (const auto& [from_s, speed] : schedule_) {
    if (t_s >= from_s) v = speed;
  }
  return v;
}

void SimDrive::drive(std::int64_t now_ns, const DriveEvents& events) {
  drivers::lowlevel::ActuatorCommand cmd;
  if (!events.driver || !events.driver(now_ns, cmd)) cmd = ghost_command(now_ns);
  std::array<char, drivers::lowlevel::kMaxFrameBytes> frame{};
  const drivers::lowlevel::EncodeResult r = drivers::lowlevel::encode_frame(cmd, frame);
  if (r.ok()) {
    world_.receive(sim::Device::lowlevel,
                   {reinterpret_cast<const std::uint8_t*>(frame.data()), r.size});
  }
}

drivers::lowlevel::ActuatorCommand SimDrive::ghost_command(std::int64_t now_ns) const {
  const sim::VehicleState& s = world_.vehicle().state();
  const sim::Track& track = world_.scenario().track;
  const double v = std::hypot(s.vx_mps, s.vy_mps);
  // Pure pursuit on the centre line with the true pose.
  const double look = std::max(5.0, 0.8 * v);
  const sim::TrackWhere where = track.locate(s.x_m, s.y_m);
  double te = 0, tn = 0, th = 0;
  track.pose_at(where.station_m + look, te, tn, th);
  const double dx = te - s.x_m, dy = tn - s.y_m;
  const double left = -std::sin(s.yaw_rad) * dx + std::cos(s.yaw_rad) * dy;
  const double wheelbase = world_.scenario().vehicle.wheelbase_m;
  const double delta_left = std::atan(2.0 * wheelbase * left / (dx * dx + dy * dy));
  const double lock = world_.scenario().vehicle.steer_lock_rad;
  drivers::lowlevel::ActuatorCommand cmd;
  cmd.steer_cmd = std::clamp(static_cast<int>(std::lround(-delta_left / lock * 127.0)), -128, 127);
  const double want = target_speed(static_cast<double>(now_ns) * 1e-9);
  const double err = want - v;
  if (want <= 0.0) {
    cmd.brake_cmd = 160;
  } else if (err > -0.3) {
    cmd.throttle_cmd = std::clamp(static_cast<int>(std::lround(40.0 + 60.0 * err)), 0, 255);
  } else {
    cmd.brake_cmd = std::clamp(static_cast<int>(std::lround(-80.0 * err)), 0, 255);
  }
  return cmd;
}

void SimDrive::run_until(std::int64_t end_ns, const DriveEvents& events) {
  for (std::int64_t t = world_.now_ns() + sim::SimWorld::kTickNs; t <= end_ns;
       t += sim::SimWorld::kTickNs) {
    // The supervisor's lines: relay closed, brake released, alive toggling (the sim's
    // hardware watchdog opens the relay otherwise).
    if (t % 10'000'000 == 0) alive_ = !alive_;
    world_.set_supervisor_lines({true, false, false, alive_});
    if (t % 50'000'000 == 0) drive(t, events);
    while (const auto f = configurator_.poll(t)) world_.receive(sim::Device::imu, f->span());
    world_.step_to(t);

    world_.take_output(sim::Device::gps, buf_);
    nmea_.feed(bytes_of(buf_), [&](const auto& m) {
      using T = std::remove_cvref_t<decltype(m)>;
      std::optional<drivers::nmea::GpsEpoch> epoch;
      if constexpr (std::is_same_v<T, drivers::nmea::Gga> ||
                    std::is_same_v<T, drivers::nmea::Rmc> ||
                    std::is_same_v<T, drivers::nmea::Gst>) {
        T stamped = m;
        stamped.rx_time_ns = t;
        if constexpr (std::is_same_v<T, drivers::nmea::Gga>) epoch = gps_.on_gga(stamped);
        if constexpr (std::is_same_v<T, drivers::nmea::Rmc>) epoch = gps_.on_rmc(stamped);
        if constexpr (std::is_same_v<T, drivers::nmea::Gst>) gps_.on_gst(stamped);
      }
      if (epoch && events.on_gps) events.on_gps(*epoch, world_.gps().last_fix());
    });

    world_.take_output(sim::Device::imu, buf_);
    xsens_.feed(bytes_of(buf_), [&](const auto& m) {
      using T = std::remove_cvref_t<decltype(m)>;
      if constexpr (std::is_same_v<T, drivers::xsens::XsensReply>) {
        configurator_.on_reply(m, t);
      } else if constexpr (std::is_same_v<T, drivers::xsens::XsensData>) {
        drivers::xsens::XsensData stamped = m;
        stamped.rx_time_ns = t;
        if (events.on_imu) events.on_imu(stamped);
      }
    });
    if (configurator_.done()) xsens_.set_legacy_output(setup_.legacy);

    world_.take_output(sim::Device::lidar, buf_);
    ibeo_.feed(bytes_of(buf_), [&](const auto& m) {
      using T = std::remove_cvref_t<decltype(m)>;
      if constexpr (std::is_same_v<T, drivers::ibeo::IbeoScan> ||
                    std::is_same_v<T, drivers::ibeo::IbeoObjectList>) {
        // Scans are large (the reader keeps one per ring slot); stamp a copy kept here.
        if constexpr (std::is_same_v<T, drivers::ibeo::IbeoScan>) {
          scan_ = m;
          scan_.rx_time_ns = t;
          if (events.on_scan) events.on_scan(scan_);
        } else {
          objects_ = m;
          objects_.rx_time_ns = t;
          if (events.on_objects) events.on_objects(objects_);
        }
      }
    });
    world_.take_output(sim::Device::lowlevel, buf_);
    lowlevel_.feed(bytes_of(buf_), [&](const auto& m) {
      using T = std::remove_cvref_t<decltype(m)>;
      if constexpr (std::is_same_v<T, drivers::lowlevel::Status>) {
        drivers::lowlevel::Status stamped = m;
        stamped.rx_time_ns = t;
        if (events.on_lowlevel) events.on_lowlevel(stamped);
      }
    });
    if (t % 10'000'000 == 0 && events.every_10ms) events.every_10ms(t);
  }
}

namespace {

bool hidden_by_obstacle(const sim::Scenario& scenario, double e0, double n0, double e1, double n1) {
  for (const sim::Obstacle& o : scenario.obstacles) {
    const double c = std::cos(o.yaw_rad), sn = std::sin(o.yaw_rad);
    for (int k = 1; k < 100; ++k) {  // the line of sight, sampled every 1 %
      const double f = k / 100.0;
      const double de = e0 + f * (e1 - e0) - o.east_m, dn = n0 + f * (n1 - n0) - o.north_m;
      const double along = c * de + sn * dn, across = -sn * de + c * dn;
      if (std::fabs(along) <= 0.5 * o.length_m + 0.2 &&
          std::fabs(across) <= 0.5 * o.width_m + 0.2) {
        return true;
      }
    }
  }
  return false;
}

}  // namespace

TrueEdges true_edges(const sim::SimWorld& world, const sim::Truth& pose, double forward_m) {
  const sim::LidarParams& lp = world.scenario().lidar;
  const double c = std::cos(pose.yaw_rad), sn = std::sin(pose.yaw_rad);
  // The lidar (on the body as it rolls with the camber), then the point `forward_m` ahead of
  // it along the car's axis.
  double de = 0, dn = 0, du = 0;
  sim::body_to_enu({pose.east_m, pose.north_m, pose.yaw_rad, pose.pitch_rad, pose.roll_rad},
                   lp.mount_x_m, lp.mount_y_m, lp.mount_z_m, de, dn, du);
  const double le = pose.east_m + de, ln = pose.north_m + dn;
  const sim::Track& track = world.scenario().track;
  // Each edge where the car's lateral line `forward_m` ahead crosses it: Newton's method on
  // the signed offset from the centre line, which changes with the lateral position at the
  // cosine of the road's heading relative to the car (in a bend the road's normal there is not
  // the car's lateral, so the edge offset along the road's normal would read short).
  const auto crossing = [&](double side, double& e, double& n) {
    double lat = side * 3.0;
    for (int k = 0; k < 6; ++k) {
      e = le + c * forward_m - sn * lat, n = ln + sn * forward_m + c * lat;
      const sim::TrackWhere w = track.locate(e, n);
      const sim::TrackPoint& seg = track.points()[w.segment];
      const double half = side > 0 ? seg.left_m : seg.right_m;
      const double slope = std::max(0.2, std::cos(pose.yaw_rad - w.heading_rad));
      lat -= (w.offset_m - side * half) / slope;
    }
    e = le + c * forward_m - sn * lat, n = ln + sn * forward_m + c * lat;
    return side * lat;
  };
  TrueEdges t;
  double left_e = 0, left_n = 0, right_e = 0, right_n = 0;
  t.left_m = crossing(1.0, left_e, left_n);
  t.right_m = crossing(-1.0, right_e, right_n);
  t.left_visible = !hidden_by_obstacle(world.scenario(), le, ln, left_e, left_n);
  t.right_visible = !hidden_by_obstacle(world.scenario(), le, ln, right_e, right_n);
  return t;
}

}  // namespace fsae::bench
