#include "tests/car/cycle_harness.hpp"

#include <cmath>

#include "estimation/angles.hpp"

namespace fsae::car::test {
namespace {

// A level car heading `heading_deg`, at rest: the Xsens in its ENU frame (sensor x forward,
// y left, z up), as car/adapt's IMU test builds it.
drivers::xsens::XsensData level_imu(double heading_deg, double accel_fwd_mps2, std::int64_t t_ns) {
  drivers::xsens::XsensData d;
  d.rx_time_ns = t_ns;
  d.present.rotation = d.present.gyro = d.present.accel = true;
  d.frame = drivers::xsens::CoordinateFrame::enu;
  const double h = heading_deg * estimation::kDegToRad;
  // Forward and left in ENU: (sin h, cos h, 0) and (-cos h, sin h, 0); up (0, 0, 1).
  const double fwd[3] = {std::sin(h), std::cos(h), 0}, left[3] = {-std::cos(h), std::sin(h), 0};
  const double up[3] = {0, 0, 1};
  for (int r = 0; r < 3; ++r) {
    d.R_LS[static_cast<std::size_t>(3 * r)] = fwd[r];
    d.R_LS[static_cast<std::size_t>(3 * r + 1)] = left[r];
    d.R_LS[static_cast<std::size_t>(3 * r + 2)] = up[r];
  }
  d.accel_mps2 = {accel_fwd_mps2, 0, 9.81};
  return d;
}

}  // namespace

CycleConfig ScriptedCar::config() {
  CycleConfig c = default_cycle_config();
  c.datum = kDatum;
  return c;
}

ScriptedCar::ScriptedCar(CycleConfig c) : cycle(c) {}

msg::OperatorCommand ScriptedCar::command(msg::OperatorCommandKind kind) const {
  msg::OperatorCommand c{};
  c.version = msg::OperatorCommand::kVersion;
  c.kind = static_cast<std::uint8_t>(kind);
  return c;
}

msg::OperatorCommand ScriptedCar::set_mode(msg::CarMode m, std::uint16_t laps) const {
  msg::OperatorCommand c = command(msg::OperatorCommandKind::set_mode);
  c.mode = static_cast<std::uint8_t>(m);
  c.laps = laps;
  return c;
}

msg::OperatorCommand ScriptedCar::manual(float steering, float throttle, float brake) const {
  msg::OperatorCommand c = command(msg::OperatorCommandKind::manual_drive);
  c.steering = steering;
  c.throttle = throttle;
  c.brake = brake;
  return c;
}

const CycleOutputs& ScriptedCar::step(std::vector<msg::OperatorCommand> commands) {
  now_ns += 10'000'000;
  const double accel_mps2 = (speed_mps - last_speed_mps_) / 0.01;
  last_speed_mps_ = speed_mps;
  east_m += speed_mps * 0.01 * std::sin(heading_deg * estimation::kDegToRad);
  north_m += speed_mps * 0.01 * std::cos(heading_deg * estimation::kDegToRad);
  for (msg::OperatorCommand& c : commands) {
    if (c.seq == 0) c.seq = ++seq;
    if (c.sent_ns == 0) c.sent_ns = now_ns;
    sent.push_back(c);
  }
  std::vector<drivers::xsens::XsensData> imu;
  if (imu_sends) imu.push_back(level_imu(heading_deg, accel_mps2, now_ns - 1'000'000));
  std::vector<drivers::nmea::GpsEpoch> gps;
  if (gps_sends && now_ns % 200'000'000 == 0) {
    const estimation::Geodetic g = estimation::GeoFrame(kDatum).to_geodetic({east_m, north_m, 0});
    drivers::nmea::GpsEpoch e;
    e.rx_time_ns = now_ns - 2'000'000;
    e.first_read_ns = now_ns - 3'000'000;
    e.valid = e.has_position = true;
    e.fix_quality = 4;  // RTK fixed
    e.num_sats = 14;
    e.hdop = 0.6;
    e.lat_deg = g.lat_deg;
    e.lon_deg = g.lon_deg;
    e.has_speed = true;
    e.speed_mps = speed_mps;
    e.has_track = speed_mps > 0.5;
    e.track_deg = heading_deg;
    gps.push_back(e);
  }
  CycleInputs in;
  in.imu = imu;
  in.gps = gps;
  in.commands = commands;
  in.links = links;
  in.safety.have = have_status;
  in.safety.status.version = msg::WatchdogStatus::kVersion;
  in.safety.status.stamp_ns = now_ns - status_age_ns;
  in.safety.status.state = watchdog_state;
  in.safety.status.driving_allowed = watchdog_state == 3 ? 1 : 0;
  const rt::HeapCalls before = rt::thread_heap_calls();
  cycle.step(now_ns, in, out);
  const rt::HeapCalls used = rt::thread_heap_calls() - before;
  heap_in_step.allocations += used.allocations;
  heap_in_step.frees += used.frees;
  return out;
}

bool ScriptedCar::settle(int max_steps) {
  for (int i = 0; i < max_steps; ++i) {
    if (!step().state.estimate_stale) return true;
  }
  return false;
}

msg::Map ScriptedCar::straight_map() {
  msg::Map m{};
  m.has_datum = true;
  m.datum = {kDatum.lat_deg, kDatum.lon_deg, kDatum.alt_m};
  for (int i = 0; i <= 40; ++i) {
    m.waypoints[m.waypoint_count++] = {{0.0, 5.0 * i}, 0.0};
  }
  return m;
}

}  // namespace fsae::car::test
