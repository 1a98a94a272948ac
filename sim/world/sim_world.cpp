#include "sim/world/sim_world.hpp"

#include <array>
#include <cmath>
#include <stdexcept>

namespace fsae::sim {
namespace {
// 2 s of 1 ms samples: covers the GPS latency and a lidar scan's mid-time with margin.
constexpr std::size_t kHistorySamples = 2000;
}  // namespace

SimWorld::SimWorld(const Scenario& scenario, const SafetyHardwareParams& safety, bool inline_lidar)
    : scenario_(scenario),
      datum_(scenario.datum_lat_deg, scenario.datum_lon_deg, scenario.datum_alt_m),
      vehicle_(scenario.vehicle),
      lowlevel_(scenario.lowlevel, scenario.vehicle.steer_lock_rad),
      gps_(scenario.gps, datum_, scenario.seed, scenario.utc_start_ns),
      imu_(scenario.imu, scenario.seed + 1),
      safety_(safety),
      driver_params_(human_driver_section().defaults()),
      human_(driver_params_, scenario.seed + 3),
      history_(kHistorySamples),
      inline_lidar_(inline_lidar) {
  // The IBEO keeps a reference to the track: point it at our own copy.
  lidar_ = std::make_unique<IbeoEmulator>(scenario_.lidar, scenario_.track, scenario_.obstacles,
                                          scenario_.seed + 2, scenario_.utc_start_ns);
  vehicle_.place(scenario_.start_east_m, scenario_.start_north_m, scenario_.start_yaw_rad);
  history_.push(make_truth());
  truth_rows_.push_back(truth_row());
}

void SimWorld::power_on(std::int64_t now_ns) {
  lowlevel_.power_on(now_ns, vehicle_.state().steer_rad);
  imu_.power_on(now_ns);
}

void SimWorld::reset_lowlevel() {
  lowlevel_.power_on(now_ns_, vehicle_.state().steer_rad);
}

void SimWorld::configure_driver(const HumanDriverParams& params) {
  driver_params_ = params;
  human_ = HumanDriver(params, scenario_.seed + 3);
}

void SimWorld::driver_on(double speed_mps) {
  if (scenario_.track.empty()) {
    throw std::invalid_argument("driver: scenario '" + scenario_.name + "' has no track to drive");
  }
  std::array<std::string, 3> words = {"driver", "on", std::to_string(speed_mps)};
  (void)parse_driver_command(words, driver_params_.max_speed_mps);  // the range check
  human_.take_wheel(speed_mps);
}

void SimWorld::driver_command(std::span<const std::string> words) {
  const DriverCommand c = parse_driver_command(words, driver_params_.max_speed_mps);
  if (c.on) {
    driver_on(c.speed_mps);
  } else {
    driver_off();
  }
}

void SimWorld::receive(Device device, std::span<const std::uint8_t> bytes) {
  switch (device) {
    case Device::gps:
      return gps_.receive(bytes);
    case Device::imu:
      return imu_.receive(bytes, now_ns_);
    case Device::lowlevel:
      return lowlevel_.receive(bytes, now_ns_);
    case Device::lidar:
      return lidar_->receive(bytes, now_ns_);
  }
}

void SimWorld::take_output(Device device, std::string& out) {
  std::string* src = device == Device::gps        ? &gps_out_
                     : device == Device::imu      ? &imu_out_
                     : device == Device::lowlevel ? &lowlevel_out_
                                                  : &lidar_out_;
  out.clear();
  out.swap(*src);
}

void SimWorld::teleport(double east_m, double north_m, double yaw_rad) {
  vehicle_.place(east_m, north_m, yaw_rad);
}
void SimWorld::gps_outage(double duration_s) {
  gps_.set_outage(now_ns_, now_ns_ + static_cast<std::int64_t>(duration_s * 1e9));
}
void SimWorld::gps_glitch(double duration_s, double east_m, double north_m) {
  gps_.set_glitch(now_ns_, now_ns_ + static_cast<std::int64_t>(duration_s * 1e9), east_m, north_m);
}
void SimWorld::lidar_error(const IbeoRegisters& registers) {
  lidar_->inject_error_warning(registers);
}

Truth SimWorld::make_truth() const {
  const auto& s = vehicle_.state();
  Truth t;
  t.time_ns = now_ns_;
  t.east_m = s.x_m;
  t.north_m = s.y_m;
  const auto w = scenario_.track.empty() ? TrackWhere{} : scenario_.track.locate(s.x_m, s.y_m);
  t.up_m = scenario_.track.empty() ? 0.0 : scenario_.track.height_m(w, s.x_m, s.y_m);
  // On the crowned road the car leans with the cross-fall: the surface falls away from the
  // centre line, so left of it the left wheels sit lower (roll negative in x-forward, y-left,
  // z-up). The IMU sees this; the planar vehicle model does not.
  if (!scenario_.track.empty() && std::abs(w.offset_m) <= w.half_width_m) {
    const double fall = std::atan(scenario_.track.surface().cross_fall);
    const double across = w.offset_m >= 0 ? -fall : fall;
    const double rel = s.yaw_rad - w.heading_rad;  // car heading relative to the road
    t.roll_rad = across * std::cos(rel);
    t.pitch_rad = across * std::sin(rel);
  }
  t.yaw_rad = s.yaw_rad;
  const double c = std::cos(s.yaw_rad), sn = std::sin(s.yaw_rad);
  t.ve_mps = s.vx_mps * c - s.vy_mps * sn;
  t.vn_mps = s.vx_mps * sn + s.vy_mps * c;
  t.yaw_rate_radps = s.yaw_rate_radps;
  t.ax_body_mps2 = s.ax_body_mps2;
  t.ay_body_mps2 = s.ay_body_mps2;
  return t;
}

void SimWorld::step_to(std::int64_t now_ns) {
  while (now_ns_ + kTickNs <= now_ns) tick(now_ns_ + kTickNs);
}

void SimWorld::tick(std::int64_t t_ns) {
  now_ns_ = t_ns;
  safety_.step(t_ns, lines_);
  lowlevel_.run_until(t_ns, vehicle_.state().steer_rad, lowlevel_out_);
  const LowLevelOutputs ll = lowlevel_.outputs();
  inputs_.steer_target_rad = ll.steer_target_rad;
  inputs_.throttle_frac = ll.throttle_frac;
  inputs_.brake_frac = ll.brake_frac;
  if (human_.at_wheel()) {
    // A person drives: the Arduino keeps running and answering, but is not obeyed.
    const ActuatorInputs h =
        human_.step(t_ns, vehicle_.state(), scenario_.track, scenario_.vehicle);
    inputs_.steer_target_rad = h.steer_target_rad;
    inputs_.throttle_frac = h.throttle_frac;
    inputs_.brake_frac = h.brake_frac;
  }
  // The safety hardware overrides whoever drives.
  if (safety_.brake_applied()) inputs_.brake_frac = 1.0;
  inputs_.drive_power = safety_.drive_power();
  if (paused_) {
    // Held in place: the car's clock follows so it resumes without a catch-up burst.
    VehicleState s = vehicle_.state();
    s.time_ns = t_ns;
    vehicle_.reset(s);
  } else {
    vehicle_.advance_to(t_ns, inputs_);
  }
  history_.push(make_truth());
  gps_.poll(t_ns, history_, gps_out_);
  imu_.poll(t_ns, history_, imu_out_);
  if (inline_lidar_) lidar_->poll(t_ns, history_, lidar_out_);
  if (t_ns % kTruthPeriodNs == 0) truth_rows_.push_back(truth_row());
}

void SimWorld::take_truth_rows(std::vector<TruthRow>& out) {
  out.clear();
  out.swap(truth_rows_);
}

TruthRow SimWorld::truth_row() const {
  const auto& s = vehicle_.state();
  const Truth& t = history_.latest();
  TruthRow r;
  r.time_s = static_cast<double>(now_ns_) * 1e-9;
  r.east_m = s.x_m;
  r.north_m = s.y_m;
  r.up_m = t.up_m;
  const auto g = datum_.to_geodetic(s.x_m, s.y_m, t.up_m);
  r.lat_deg = g.lat_deg;
  r.lon_deg = g.lon_deg;
  r.heading_deg = compass_deg_from_yaw(s.yaw_rad);
  r.vx_mps = s.vx_mps;
  r.vy_mps = s.vy_mps;
  r.yaw_rate_radps = s.yaw_rate_radps;
  r.steer_rad = s.steer_rad;
  r.throttle_frac = s.drive_frac;
  r.brake_frac = s.brake_frac;
  r.drive_power = safety_.drive_power();
  r.brake_applied = safety_.brake_applied();
  r.ebrake_latched = lowlevel_.emergency_brake();
  r.watchdog_tripped = safety_.watchdog_tripped();
  r.alarm = safety_.alarm();
  r.paused = paused_;
  r.human_driver = human_.at_wheel();
  return r;
}

}  // namespace fsae::sim
