#include "control/control_params.hpp"

#include <numbers>

#include "control/controllers/lqr_design.hpp"

namespace fsae::control {

using config::integer;
using config::real;
using config::Section;
using config::text;

const Section<TrajectoryParams>& trajectory_section() {
  using P = TrajectoryParams;
  static const Section<P> s{
      "control.trajectory",
      {// Paper §6: the test map was driven with a 2.5 m waypoint radius.
       real("waypoint_radius_m", &P::waypoint_radius_m, "m", 0.5, 10, 2.5,
            "A waypoint is reached within this distance"),
       real("pass_capture_m", &P::pass_capture_m, "m", 1, 50, 8,
            "A waypoint passed outside its radius counts only within this distance"),
       // The original spline ran through the next 3 waypoints (Control::GetInterpolatedVector).
       integer("spline_waypoints", &P::spline_waypoints, "", 1, 7, 3,
               "Waypoints ahead of the car the trajectory spline passes through"),
       // fsae-bench-drive (2026-12-14, heading PID kp 2, true cross-track RMS with RTK, paper loop
       // / autocross): 0.25 m 0.069 / 0.077, 0.5 m 0.073 / 0.077, 1 m 0.087 / 0.078, 2 m 0.19 /
       // 0.12: the bearing further along the spline cuts the turns.
       real("lookahead_m", &P::lookahead_m, "m", 0.05, 10, 0.5,
            "Distance along the spline at which the required bearing is taken")}};
  return s;
}

const Section<SteeringParams>& steering_section() {
  using P = SteeringParams;
  static const Section<P> s{
      "control.steering",
      // fsae-bench-drive (2026-12-14), both tuned: Stanley 0.03-0.04 m true cross-track RMS
      // with RTK on both laps, the heading PID 0.07-0.08 m; with the consumer GPS both are
      // within 0.03 m of each other (the GPS's drift dominates).
      {text("controller", &P::controller, "stanley", {"heading_pid", "stanley", "lqr"},
            "Lateral controller: the paper's heading PID, Stanley or LQR"),
       // fsae-bench-drive (2026-12-14; RTK, paper loop / autocross, true cross-track RMS against
       // the path driven while recording, look-ahead 0.5 m): kp 1.5 0.12 / 0.16 m, 1.75 0.072 /
       // 0.105, 2 0.073 / 0.077, 2.5 0.107 / 0.078, 3 0.128 / 0.096. (Against the map's chords,
       // an earlier figure, kp 2.5 had looked best.)
       real("kp", &P::kp, "1/rad", 0, 20, 2.0, "Heading PID: steering per radian of error"),
       real("ki", &P::ki, "1/(rad s)", 0, 20, 0.05, "Heading PID: integral gain"),
       real("kd", &P::kd, "s/rad", 0, 5, 0.1, "Heading PID: gain on the heading rate"),
       // The sim's steering servo slews 0.9 rad/s over a 0.42 rad lock (sim/vehicle), ~2.1
       // locks/s; a command limited to that as well only adds a second lag on top of the
       // servo's own (fsae-bench-drive: 0.25 m against 0.09 m RMS with kp 2.5), so twice it.
       real("rate_limit_per_s", &P::rate_limit_per_s, "1/s", 0, 100, 4.0,
            "Largest change of normalised steering per second (0 = none)"),
       real("max_steer_angle_deg", &P::max_steer_angle_deg, "deg", 5, 45, 24,
            "Road-wheel angle at full lock")}};
  return s;
}

const Section<StanleyParams>& stanley_section() {
  using P = StanleyParams;
  static const Section<P> s{
      "control.stanley",
      // Tuned with fsae-bench-drive (2026-12-14; true cross-track RMS, RTK paper loop /
      // autocross, heading gain 0.7): k 2 0.034 / 0.053 m, 2.5 0.029 / 0.040, 3 0.032 / 0.034,
      // 4 unstable on the autocross with the consumer GPS (its fixes' steps). Softening 0.5..4
      // m/s moved the RMS by under 0.01 m.
      {real("gain_per_s", &P::gain_per_s, "1/s", 0, 20, 2.5, "Cross-track gain k"),
       real("softening_mps", &P::softening_mps, "m/s", 0.1, 10, 1.0,
            "Speed added in the cross-track term so it stays finite at standstill"),
       // Measured as above (k 3): 0.7 0.032 / 0.034 m, 1 (Hoffmann's) 0.103 / 0.069, 1.3 0.18 /
       // 0.13: the full heading term with the simulated servo's slew and lag overshoots in
       // every turn.
       // Again after the ESKF's better heading (commit a4a0351; --no-landmarks, k 2.5): 0.6
       // 0.068 / 0.079 m, 0.7 0.048 / 0.059, 0.8 0.044 / 0.047, 1 0.081 / 0.059.
       real("heading_gain", &P::heading_gain, "", 0, 3, 0.8,
            "Weight of the heading error (1 = Hoffmann's Stanley)"),
       // Measured as above (k 3, heading gain 1): 0.05 s and 0.15 s made it 0.002-0.008 m worse;
       // the servo's slew already damps the yaw.
       real("yaw_rate_gain_s", &P::yaw_rate_gain_s, "s", 0, 2, 0.0,
            "Road-wheel angle per rad/s of yaw rate beyond the path's (damping; 0 = none)"),
       // The heading term at the front axle already is the curve's steady steer (the front
       // wheel's velocity is along the path there), so the feed-forward counts the curve twice:
       // measured gain 1 0.75 / 0.64 m, 0.3 0.18 / 0.13, 0 0.10 / 0.07 (k 3, heading gain 1).
       // Kept for a reference point further back, where it is not redundant.
       real("feedforward_gain", &P::feedforward_gain, "", 0, 2, 0.0,
            "Weight of the curvature feed-forward (0 = none)")}};
  return s;
}

const Section<LqrParams>& lqr_section() {
  using P = LqrParams;
  static const Section<P> s{
      "control.lqr",
      {// Bryson's rule weights: the deviation of each state worth one unit of cost.
       real("lateral_error_m", &P::lateral_error_m, "m", 0.001, 10, 0.1,
            "Lateral error of the centre of mass weighted as one unit"),
       real("lateral_rate_mps", &P::lateral_rate_mps, "m/s", 0.001, 100, 1.0,
            "Lateral error rate weighted as one unit"),
       real("heading_error_rad", &P::heading_error_rad, "rad", 0.001, 3, 0.1,
            "Heading error weighted as one unit"),
       real("heading_rate_radps", &P::heading_rate_radps, "rad/s", 0.001, 100, 1.0,
            "Heading error rate weighted as one unit"),
       real("steer_rad", &P::steer_rad, "rad", 0.001, 1, 0.1,
            "Road-wheel angle command weighted as one unit"),
       // Linear model, 4 locks/s rate limit, 0.5-2 m offsets at 2-20 m/s (2026-12-21): without
       // it the 20 m/s gains diverge from a 0.5 m offset; 5 and 10 both settle in 1.4 s.
       real("steer_lateral_accel_mps2", &P::steer_lateral_accel_mps2, "m/s^2", 0.5, 50, 5,
            "At speed the command weighted as one unit is the steer for this lateral accel"),
       // As above: unbounded, a 1 m offset at 10 m/s asks 0.94 rad at once and diverges.
       real("max_approach_rad", &P::max_approach_rad, "rad", 0, 1.5, 0.2,
            "Heading error at which a large offset is closed (0 = unbounded)"),
       // fsae-bench-drive --no-landmarks (2026-12-21; true cross-track RMS, RTK paper loop /
       // autocross, preview 0.2 s): gain 1 0.068 / 0.075 m, 0.8 0.051 / 0.058, 0.6 0.040 / 0.047
       // (consumer GPS 0.28-0.29 / 0.50-0.51 throughout). The route's Catmull-Rom curvature
       // steps at every waypoint and sags between them; less of it steers more smoothly.
       real("feedforward_gain", &P::feedforward_gain, "", 0, 1.5, 0.6,
            "Weight of the curvature's steady-state steer and heading (0 = none)"),
       // As above, gain 1: preview 0 0.079 / 0.105 m and 1.2 g peaks in the autocross slalom
       // (the feedback alone lags the servo), 0.1 s 0.067 / 0.074, 0.2 s 0.068 / 0.075 with
       // 0.74 / 0.75 g, 0.3 s 1.06 / 1.16 g.
       real("preview_s", &P::preview_s, "s", 0, 2, 0.2,
            "The fed-forward curvature is the route's this long ahead at the speed"),
       // The sim's dynamic model holds from 4 m/s, blended from 2 m/s (sim/vehicle): below the
       // first speed the first gains hold.
       real("min_speed_mps", &P::min_speed_mps, "m/s", 0.5, 10, 1.0,
            "Lowest speed of the gain table"),
       real("speed_step_mps", &P::speed_step_mps, "m/s", 0.5, 5, 1.0,
            "Speed step of the gain table (up to control.speed.max_speed_mps and one step more)"),
       real("design_step_s", &P::design_step_s, "s", 0.001, 0.1, 0.01,
            "Control period the gains are designed for (the 100 Hz loop's)")}};
  return s;
}

const Section<trajectory::SpeedConfig>& speed_section() {
  using P = trajectory::SpeedConfig;
  static const Section<P> s{
      "control.speed",
      {real("max_speed_mps", &P::max_speed_mps, "m/s", 0.5, 25, 10, "Top desired speed"),
       real("lateral_accel_mps2", &P::lateral_accel_mps2, "m/s^2", 0.5, 15, 4,
            "Lateral acceleration allowed in curves"),
       real("decel_mps2", &P::decel_mps2, "m/s^2", 0.2, 10, 2.5,
            "Deceleration planned into slower sections and the end of the map"),
       real("creep_speed_mps", &P::creep_speed_mps, "m/s", 0, 3, 0.8,
            "Least desired speed until the last waypoint is reached"),
       integer("curvature_span", &P::curvature_span, "waypoints", 1, 8, 1,
               "Curvature at a waypoint from the circle through it and this many each side")}};
  return s;
}

const Section<ThrottleParams>& throttle_section() {
  using P = ThrottleParams;
  static const Section<P> s{
      "control.throttle",
      {real("kp", &P::kp, "1/(m/s)", 0, 10, 0.15, "Incremental PID: throttle per change of error"),
       real("ki", &P::ki, "1/(m s^-1 s)", 0, 10, 0.12, "Incremental PID: throttle rate per error"),
       real("kd", &P::kd, "s/(m/s)", 0, 5, 0.0, "Incremental PID: gain on acceleration"),
       real("max_fraction", &P::max_fraction, "", 0, 1, 0.8, "Largest throttle (fraction of full)"),
       real("rate_limit_per_s", &P::rate_limit_per_s, "1/s", 0, 100, 1.0,
            "Largest throttle change per second (0 = none)")}};
  return s;
}

const Section<BrakeParams>& brake_section() {
  using P = BrakeParams;
  static const Section<P> s{
      "control.brake",
      {real("kp", &P::kp, "1/(m/s)", 0, 10, 0.3, "Brake per m/s of overspeed"),
       real("ki", &P::ki, "1/(m s^-1 s)", 0, 10, 0.2, "Integral gain on overspeed"),
       real("kd", &P::kd, "s/(m/s)", 0, 5, 0.0, "Gain on deceleration"),
       real("deadband_mps", &P::deadband_mps, "m/s", 0, 3, 0.3,
            "Overspeed tolerated before braking (throttle alone slows that much)"),
       real("max_fraction", &P::max_fraction, "", 0.1, 1, 1.0, "Largest brake while following"),
       real("rate_limit_per_s", &P::rate_limit_per_s, "1/s", 0, 100, 4.0,
            "Largest brake change per second (0 = none)"),
       real("hold_fraction", &P::hold_fraction, "", 0.1, 1, 0.6,
            "Brake held once stopped, until the next run"),
       real("stop_speed_mps", &P::stop_speed_mps, "m/s", 0.05, 2, 0.2,
            "Below this speed a stopping car is stopped and the hold brake applies")}};
  return s;
}

const Section<supervision::SupervisionConfig>& supervision_section() {
  using P = supervision::SupervisionConfig;
  static const Section<P> s{"control.supervision",
                            {real("fence_distance_m", &P::fence_distance_m, "m", 0.5, 20, 2.75,
                                  "Emergency when the car comes this close to a fence post"),
                             real("max_estimate_age_s", &P::max_estimate_age_s, "s", 0.01, 2, 0.25,
                                  "An estimate older than this is stale")}};
  return s;
}

const Section<map::RecorderConfig>& recording_section() {
  using P = map::RecorderConfig;
  static const Section<P> s{
      "control.recording",
      {real("spacing_m", &P::spacing_m, "m", 0.5, 50, 5.5,
            "Driven distance between recorded waypoints"),
       real("max_step_m", &P::max_step_m, "m", 1, 200, 30,
            "A position update jumping further than this is rejected as a glitch")}};
  return s;
}

const Section<localisation::LandmarkOffsetConfig>& landmarks_section() {
  using P = localisation::LandmarkOffsetConfig;
  static const Section<P> s{
      "control.landmarks",
      {// The autocross's cones stand 4.6 m apart across the track: under half of that a
       // sighting cannot match the cone opposite.
       real("gate_m", &P::gate_m, "m", 0.1, 10, 2.0,
            "A landmark sighting further than this from every recorded one is not matched"),
       // The lidar's object centres are exact to 1 cm in the simulator; what remains is the
       // fused heading (0.5 deg at 15 m: 0.13 m) and the pose's timing.
       real("sighting_sigma_m", &P::sighting_sigma_m, "m", 0.01, 5, 0.2,
            "Position error of one landmark sighting"),
       // sim/devices/gps_profile.cpp: the consumer bias's correlation time.
       real("drift_time_s", &P::drift_time_s, "s", 1, 3600, 120,
            "Correlation time of the GPS error the map-relative offset follows"),
       real("max_offset_m", &P::max_offset_m, "m", 0.1, 50, 5,
            "A larger map-relative offset is refused (a wrong landmark map)")}};
  return s;
}

void bind_control_params(config::Loader& loader, ControlParams& p) {
  loader.bind(trajectory_section(), p.trajectory);
  loader.bind(steering_section(), p.steering);
  loader.bind(stanley_section(), p.stanley);
  loader.bind(speed_section(), p.speed);
  loader.bind(throttle_section(), p.throttle);
  loader.bind(brake_section(), p.brake);
  loader.bind(supervision_section(), p.supervision);
  loader.bind(recording_section(), p.recording);
  loader.bind(landmarks_section(), p.landmarks);
  loader.bind(lqr_section(), p.lqr);
  loader.bind(trajectory::grip_speed_section(), p.grip);
  loader.bind(config::vehicle_dynamics_section(), p.dynamics);
  loader.bind(controllers::longitudinal_section(), p.longitudinal);
}

ControlParams default_control_params() {
  return {trajectory_section().defaults(),
          steering_section().defaults(),
          stanley_section().defaults(),
          speed_section().defaults(),
          throttle_section().defaults(),
          brake_section().defaults(),
          supervision_section().defaults(),
          recording_section().defaults(),
          landmarks_section().defaults(),
          lqr_section().defaults(),
          trajectory::grip_speed_section().defaults(),
          config::default_vehicle_dynamics(),
          controllers::longitudinal_section().defaults()};
}

racing::CarLimits control_car(const ControlParams& p) {
  return trajectory::car_limits(p.dynamics, p.stanley.wheelbase_m);
}

map::Status make_control_config(const ControlParams& p, ControlConfig& out) {
  using map::Status;
  if (p.trajectory.pass_capture_m <= p.trajectory.waypoint_radius_m) {
    return Status::failure(
        "control.trajectory.pass_capture_m must be larger than control.trajectory."
        "waypoint_radius_m");
  }
  if (p.speed.creep_speed_mps >= p.speed.max_speed_mps) {
    return Status::failure(
        "control.speed.creep_speed_mps must be below control.speed.max_speed_mps");
  }
  if (p.brake.stop_speed_mps >= p.speed.max_speed_mps) {
    return Status::failure(
        "control.brake.stop_speed_mps must be below control.speed.max_speed_mps");
  }
  out.car = control_car(p);
  if (const Status s = trajectory::make_grip_speed_config(p.grip, out.car, out.grip); !s.ok()) {
    return s;
  }
  out.longitudinal = p.longitudinal;
  const double deg = std::numbers::pi / 180.0;
  out.progress = {p.trajectory.waypoint_radius_m, p.trajectory.pass_capture_m};
  out.reference = {p.trajectory.spline_waypoints, p.trajectory.lookahead_m};
  out.speed = p.speed;
  out.lateral = p.steering.controller == "stanley" ? LateralController::stanley
                : p.steering.controller == "lqr"   ? LateralController::lqr
                                                   : LateralController::heading_pid;
  out.steering = {p.steering.kp, p.steering.ki, p.steering.kd,
                  -1.0,          1.0,           p.steering.rate_limit_per_s};
  out.stanley = {
      p.stanley.gain_per_s,        p.stanley.softening_mps,   p.steering.max_steer_angle_deg * deg,
      p.steering.rate_limit_per_s, p.stanley.heading_gain,    p.stanley.yaw_rate_gain_s,
      p.stanley.wheelbase_m,       p.stanley.feedforward_gain};
  out.front_axle_m = p.stanley.front_axle_m;
  const LqrParams& q = p.lqr;
  const controllers::LqrDesign design{
      {p.dynamics.mass_kg, p.dynamics.yaw_inertia_kgm2, p.dynamics.cornering_stiffness_front_npr,
       p.dynamics.cornering_stiffness_rear_npr, q.wheelbase_m, q.cg_to_front_m,
       p.dynamics.steer_lag_s},
      {q.lateral_error_m, q.lateral_rate_mps, q.heading_error_rad, q.heading_rate_radps,
       q.steer_rad, q.steer_lateral_accel_mps2},
      q.min_speed_mps,
      p.speed.max_speed_mps + q.speed_step_mps,
      q.speed_step_mps,
      q.design_step_s,
      p.steering.max_steer_angle_deg * deg,
      p.steering.rate_limit_per_s};
  if (const auto r = controllers::design_lqr(design, out.lqr); !r.error.empty()) {
    return Status::failure(r.error);
  }
  out.lqr.max_approach_rad = q.max_approach_rad;
  out.lqr.feedforward_gain = q.feedforward_gain;
  out.cg_from_antenna_m = q.cg_from_antenna_m;
  out.lqr_preview_s = q.preview_s;
  out.throttle = {p.throttle.kp, p.throttle.ki,           p.throttle.kd,
                  0.0,           p.throttle.max_fraction, p.throttle.rate_limit_per_s};
  out.brake = {
      {p.brake.kp, p.brake.ki, p.brake.kd, 0.0, p.brake.max_fraction, p.brake.rate_limit_per_s},
      p.brake.deadband_mps};
  out.hold_brake_fraction = p.brake.hold_fraction;
  out.stop_speed_mps = p.brake.stop_speed_mps;
  out.supervision = p.supervision;
  return Status::success();
}

}  // namespace fsae::control
