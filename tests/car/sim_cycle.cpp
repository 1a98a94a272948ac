#include "tests/car/sim_cycle.hpp"

#include <chrono>
#include <stdexcept>

#include "car/adapt/actuator.hpp"
#include "safety/supervisor.hpp"

namespace fsae::car::test {

sim::Scenario fitted_scenario(sim::Scenario s, const config::VehicleGeometry& g) {
  if (g.antenna_x_m != 0 || g.antenna_y_m != 0) {
    throw std::invalid_argument(
        "the simulator's GPS antenna is at the centre of mass: vehicle.antenna_x_m and "
        "vehicle.antenna_y_m must be 0 for the in-process simulated car");
  }
  s.vehicle.wheelbase_m = g.wheelbase_m;
  s.vehicle.cg_to_front_m = g.cg_to_front_m;
  s.lidar.mount_x_m = g.lidar_x_m;
  s.lidar.mount_y_m = g.lidar_y_m;
  s.lidar.mount_z_m = g.lidar_z_m;
  return s;
}

CycleConfig cycle_config_for(const sim::Scenario& scenario, CycleConfig c) {
  c.road_edges.mount_pitch_deg = scenario.lidar.mount_pitch_deg;
  c.datum =
      estimation::Geodetic{scenario.datum_lat_deg, scenario.datum_lon_deg, scenario.datum_alt_m};
  c.lidar_utc_at_zero_ns = scenario.utc_start_ns;
  return c;
}

SimCycle::SimCycle(const sim::Scenario& scenario, bench::SpeedSchedule schedule,
                   const CycleConfig& base, bool with_lidar)
    : drive_(fitted_scenario(scenario, base.vehicle), std::move(schedule), with_lidar),
      config_(cycle_config_for(scenario, base)),
      cycle_(config_),
      with_lidar_(with_lidar) {
  gps_.reserve(16), imu_.reserve(64), scans_.reserve(4), objects_.reserve(4);
  status_.reserve(4), commands_.reserve(kMaxRepliesPerCycle);
  // SimDrive ticks its every_10ms at the cycle's default period.
  if (config_.period_ns != 10'000'000) {
    throw std::invalid_argument("SimCycle runs the cycle at 10 ms only");
  }
  events_.on_gps = [this](const drivers::nmea::GpsEpoch& e, const sim::GpsFixRecord& r) {
    if (extra.on_gps) extra.on_gps(e, r);
    gps_.push_back(e);
  };
  events_.on_imu = [this](const drivers::xsens::XsensData& d) {
    if (extra.on_imu) extra.on_imu(d);
    imu_.push_back(d);
  };
  events_.on_scan = [this](const drivers::ibeo::IbeoScan& s) {
    if (extra.on_scan) extra.on_scan(s);
    scans_.push_back(s);
  };
  events_.on_objects = [this](const drivers::ibeo::IbeoObjectList& o) {
    if (extra.on_objects) extra.on_objects(o);
    objects_.push_back(o);
  };
  events_.on_lowlevel = [this](const drivers::lowlevel::Status& s) {
    if (extra.on_lowlevel) extra.on_lowlevel(s);
    status_.push_back(s);
  };
  events_.driver = [this](std::int64_t, drivers::lowlevel::ActuatorCommand& cmd) {
    if (ghost_brake) {
      cmd = {};
      cmd.brake_cmd = 160;
      return true;
    }
    if (ghost_drives) return false;
    cmd = adapt::to_lowlevel(out_.command);
    return true;
  };
  events_.every_10ms = [this](std::int64_t t) { step(t); };
}

msg::OperatorCommand SimCycle::command(msg::OperatorCommandKind kind) const {
  msg::OperatorCommand c{};
  c.version = msg::OperatorCommand::kVersion;
  c.kind = static_cast<std::uint8_t>(kind);
  return c;
}

msg::OperatorCommand SimCycle::set_mode(msg::CarMode m, std::uint16_t laps) const {
  msg::OperatorCommand c = command(msg::OperatorCommandKind::set_mode);
  c.mode = static_cast<std::uint8_t>(m);
  c.laps = laps;
  return c;
}

void SimCycle::send(msg::OperatorCommand c) {
  if (c.seq == 0) c.seq = ++seq_;
  if (c.sent_ns == 0) c.sent_ns = drive_.world().now_ns();
  commands_.push_back(c);
}

void SimCycle::step(std::int64_t now_ns) {
  CycleInputs in;
  in.gps = gps_;
  in.imu = imu_;
  in.scans = scans_;
  in.objects = objects_;
  in.lowlevel_status = status_;
  in.commands = commands_;
  in.safety.have = true;
  in.safety.status.version = msg::WatchdogStatus::kVersion;
  in.safety.status.stamp_ns = now_ns;
  in.safety.status.state = static_cast<std::uint8_t>(safety::State::driving);
  in.safety.status.driving_allowed = 1;
  in.links = {msg::DeviceHealth::streaming, msg::DeviceHealth::streaming,
              with_lidar_ ? msg::DeviceHealth::streaming : msg::DeviceHealth::absent,
              msg::DeviceHealth::streaming};
  if (before_step) before_step(now_ns, in);
  const auto t0 = std::chrono::steady_clock::now();
  cycle_.step(now_ns, in, out_);
  if (time_steps) {
    time_steps->push_back(
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
  }
  gps_.clear(), imu_.clear(), scans_.clear(), objects_.clear(), status_.clear();
  commands_.clear();
  if (after_step) after_step(now_ns, out_);
}

void SimCycle::run_until(std::int64_t end_ns) {
  drive_.run_until(end_ns, events_);
}

}  // namespace fsae::car::test
