#include "control/control_step.hpp"

#include <algorithm>
#include <cmath>

namespace fsae::control {

using supervision::emergency_invalid_input;

constexpr double kMaxStepDt_s = 0.1;

namespace {

// The route the loop drives: the map's racing line when it has one (issue 17 item 2), each
// point with the speed limit of the waypoint nearest it, else the waypoints themselves. The
// fence posts and everything else stay the map's.
void route_of(const map::Map& m, map::Map& out) {
  out = m;
  if (m.racing_line_count < 2) return;
  for (std::size_t i = 0; i < m.racing_line_count; ++i) {
    const map::EnuPoint& p = m.racing_line_points[i];
    double best_m2 = INFINITY;
    double limit_mps = 0.0;
    // Brute force, off the loop: 4096 x 4096 squared distances is some 20 ms at worst.
    for (const map::Waypoint& w : m.route()) {
      const double de = w.pos.east_m - p.east_m, dn = w.pos.north_m - p.north_m;
      if (de * de + dn * dn < best_m2) {
        best_m2 = de * de + dn * dn;
        limit_mps = w.speed_limit_mps;
      }
    }
    out.waypoints[i] = map::Waypoint{p, limit_mps, 0.0, 0.0};
  }
  out.waypoint_count = m.racing_line_count;
}

}  // namespace

void prepare_map(const map::Map& m, const trajectory::SpeedConfig& c, PreparedMap& out) {
  route_of(m, out.map);
  trajectory::build_speed_profile(out.map, c, out.profile);
}

map::Status prepare_map(const map::Map& m, const ControlConfig& c, PreparedMap& out) {
  route_of(m, out.map);
  if (c.grip.rule == trajectory::SpeedRule::grip) {
    return trajectory::build_grip_profile(out.map, c.speed, c.car, c.grip, out.profile);
  }
  trajectory::build_speed_profile(out.map, c.speed, out.profile);
  return map::Status::success();
}

namespace {

bool finite_estimate(const Estimate& e) {
  return std::isfinite(e.position.east_m) && std::isfinite(e.position.north_m) &&
         std::isfinite(e.heading_rad) && std::isfinite(e.speed_mps);
}

void start_run(const ControlConfig& c, const map::Map& m, ControlState& s, const Estimate& e) {
  trajectory::start_progress(m, c.progress, s.progress, e.position, e.heading_rad);
  s.heading_pid = {};
  s.stanley = {};
  s.stanley.output = s.steering;
  s.lqr = {};
  s.lqr.output = s.steering;
  s.lqr.servo_model_rad = s.steering * c.lqr.max_steer_angle_rad;
  s.heading_pid.pid.output = s.steering;
  s.brake_pid = {};
  controllers::throttle_pid_reset(s.throttle_pid);
  s.mode = ControlMode::following;
}

// Steering toward zero at the rate limit: a frozen or jumping wheel is worse than a straight one
// when the estimate cannot be trusted.
double centre(const ControlConfig& c, double steering, double dt_s) {
  if (c.steering.rate_limit_per_s <= 0.0) return 0.0;
  const double step = c.steering.rate_limit_per_s * dt_s;
  return std::clamp(0.0, steering - step, steering + step);
}

// Braking to a standstill has no dead band: with one, a car rolling between the stop speed and
// the dead band (0.2..0.3 m/s by default) would coast unbraked, down a slope for ever.
double stop_brake(const ControlConfig& c, ControlState& s, const Estimate& e, double dt_s) {
  controllers::BrakePidConfig stop = c.brake;
  stop.deadband_mps = 0.0;
  return controllers::brake_pid_step(stop, s.brake_pid, 0.0, e.speed_mps, dt_s);
}

// The LQR's error is the centre of mass's, from the route's curve, and its feed-forward the
// curvature a preview ahead. Progress moves on to the next waypoint within its radius (2.5 m)
// of it, so for a while the centre of mass lies behind the new segment's start, where the
// segment's end tangent stands in: its heading jumps by the turn ahead and the offset is
// measured square to it (fsae-bench-drive, 2026-12-21: 0.25 rad heading-error steps at every
// waypoint of a turn, 1.1 g peaks). There the previous segment's curve, which the point is
// still on, is used; a preview point past the segment's end is taken on the next segment.
trajectory::RoutePoint lqr_route_point(const map::Map& m, const trajectory::ProgressState& s,
                                       const map::EnuPoint& p) {
  const trajectory::RoutePoint here = trajectory::nearest_on_route(m, s, p);
  if (!here.valid || (here.u > 0.0 && here.u < 1.0)) return here;
  const std::size_t n = m.waypoint_count;
  trajectory::ProgressState other = s;
  if (here.u <= 0.0) {
    if (s.next > 0) {
      other.next = s.next - 1;
    } else if (m.closed && n > 2 && (s.laps > 0 || s.first != 0)) {
      other.next = n - 1;
    } else {
      return here;
    }
  } else if (s.next + 1 < n) {
    other.next = s.next + 1;
  } else if (m.closed && n > 2) {
    other.next = 0;
    other.laps = s.laps + 1;
  } else {
    return here;
  }
  const trajectory::RoutePoint there = trajectory::nearest_on_route(m, other, p);
  return there.valid && there.u > 0.0 && there.u < 1.0 ? there : here;
}

map::EnuPoint ahead_of(const map::EnuPoint& p, double heading_rad, double distance_m) {
  return {p.east_m + distance_m * std::sin(heading_rad),
          p.north_m + distance_m * std::cos(heading_rad)};
}

// The shared lateral input at a controller's own point on the path (Stanley's front axle, the
// LQR's centre of mass), with the car's motion from the estimate.
controllers::LateralInput lateral_input(double path_heading_rad, double path_curvature_1pm,
                                        double cross_track_m, const Estimate& e) {
  return {path_heading_rad, path_curvature_1pm, e.heading_rad,
          e.yaw_rate_radps, cross_track_m,      e.speed_mps};
}

double lateral(const ControlConfig& c, ControlState& s, const map::Map& m,
               const trajectory::Reference& r, const Estimate& e, double dt_s) {
  if (c.lateral == LateralController::stanley) {
    return controllers::stanley_step(
        c.stanley, s.stanley,
        lateral_input(r.path_heading_rad, r.path_curvature_1pm, r.cross_track_m, e), dt_s);
  }
  if (c.lateral == LateralController::lqr) {
    const map::EnuPoint cg = ahead_of(e.position, e.heading_rad, c.cg_from_antenna_m);
    const trajectory::RoutePoint p = lqr_route_point(m, s.progress, cg);
    if (!p.valid) return s.steering;
    const double preview_m = std::max(0.0, e.speed_mps) * c.lqr_preview_s;
    const trajectory::RoutePoint f =
        preview_m > 0.0 ? lqr_route_point(m, s.progress, ahead_of(cg, e.heading_rad, preview_m))
                        : p;
    const controllers::LqrInput in{
        lateral_input(p.heading_rad, p.curvature_1pm, p.cross_track_m, e),
        f.valid ? f.curvature_1pm : p.curvature_1pm};
    return controllers::lqr_step(c.lqr, s.lqr, in, dt_s);
  }
  return controllers::heading_pid_step(c.steering, s.heading_pid, r.bearing_rad, e.heading_rad,
                                       dt_s);
}

// The speed profile's planned acceleration ahead of the car (the brake's lag ahead), fed
// forward through [vehicle.dynamics]' force model; braking fades out below the desired speed and
// none is planned on the creep floor (LongitudinalFfConfig).
controllers::LongitudinalFf longitudinal_ff(const ControlConfig& c, const PreparedMap& pm,
                                            ControlState& s, const trajectory::Reference& ref,
                                            const Estimate& e, double desired_mps) {
  const bool grip = c.grip.rule == trajectory::SpeedRule::grip;
  const double speed_mps = std::max(0.0, e.speed_mps);
  double a = trajectory::planned_accel_mps2(
      pm.profile, pm.map, s.progress.next, ref.distance_to_next_m,
      speed_mps * c.longitudinal.preview_s, grip ? c.grip.decel_mps2 : c.speed.decel_mps2,
      grip ? c.grip.top_speed_mps : c.speed.max_speed_mps);
  // The grip rule scales its speeds by sqrt(confidence), so v dv/ds by the confidence itself.
  if (grip) a *= trajectory::confidence_fraction(c.grip, e.position_sigma_m);
  if (a < 0.0) {
    const double below_mps = desired_mps - speed_mps;
    a = desired_mps <= c.speed.creep_speed_mps
            ? 0.0
            : a * std::clamp(1.0 - below_mps / c.longitudinal.brake_fade_mps, 0.0, 1.0);
  }
  s.planned_accel_mps2 = a;
  return controllers::longitudinal_feedforward(c.longitudinal, c.car, a, speed_mps);
}

}  // namespace

ControlOutput control_step(const ControlConfig& c, const PreparedMap& pm, ControlState& s,
                           const ControlInput& in) {
  ControlOutput out;
  const map::Map& m = pm.map;
  const Estimate& e = in.estimate;
  double dt_s = 0.0;
  if (s.has_time && in.now_ns > s.last_now_ns) {
    // A stalled loop must not hand the integrators a second of error at once; longer gaps are
    // the staleness check's business.
    dt_s = std::min(kMaxStepDt_s, static_cast<double>(in.now_ns - s.last_now_ns) * 1e-9);
  }
  s.has_time = true;
  s.last_now_ns = std::max(s.last_now_ns, in.now_ns);

  const bool rising = in.engage && !s.engage_was;
  const bool falling = !in.engage && s.engage_was;
  s.engage_was = in.engage;

  const bool valid = finite_estimate(e);
  const double age_s = static_cast<double>(in.now_ns - e.stamp_ns) * 1e-9;
  const supervision::FenceCheck fence =
      valid ? supervision::check_fences(m, c.supervision, e.position) : supervision::FenceCheck{};
  std::uint32_t causes =
      supervision::emergency_causes(c.supervision, fence, e.stale, age_s, in.sensors);
  if (!valid) causes |= emergency_invalid_input;
  out.nearest_fence_m = fence.nearest_m;
  out.causes_now = causes;

  // Mode transitions.
  if (s.mode == ControlMode::emergency && falling) {
    s.mode = ControlMode::holding;
    s.latched_reasons = 0;
  }
  if (rising && s.mode != ControlMode::emergency && causes == 0 && m.waypoint_count > 0) {
    start_run(c, m, s, e);
  }
  const bool engaged = s.mode == ControlMode::following || s.mode == ControlMode::stopping;
  // Holding still needs its inputs: a stale link could lose the brake command. A fence post
  // next to where the car stands is no reason to cut power to a stopped car.
  const std::uint32_t holding_causes = causes & ~std::uint32_t{supervision::emergency_fence_post};
  if ((engaged && causes != 0) || (s.mode == ControlMode::holding && holding_causes != 0)) {
    s.latched_reasons |= engaged ? causes : holding_causes;
    s.mode = ControlMode::emergency;
  } else if (s.mode == ControlMode::emergency) {
    s.latched_reasons |= causes;
  }
  if (s.mode == ControlMode::following && !in.engage) s.mode = ControlMode::stopping;

  trajectory::Reference ref;
  if (s.mode == ControlMode::following) {
    trajectory::update_progress(m, c.progress, s.progress, e.position);
    if (s.progress.finished) s.mode = ControlMode::stopping;
  }
  if (s.mode == ControlMode::following || s.mode == ControlMode::stopping) {
    const map::EnuPoint axle{e.position.east_m + c.front_axle_m * std::sin(e.heading_rad),
                             e.position.north_m + c.front_axle_m * std::cos(e.heading_rad)};
    ref = trajectory::compute_reference(m, c.reference, s.progress, e.position, axle, s.spline);
  }

  ActuatorCommand cmd;
  switch (s.mode) {
    case ControlMode::following: {
      if (ref.valid) s.steering = lateral(c, s, m, ref, e, dt_s);
      const double desired =
          c.grip.rule == trajectory::SpeedRule::grip
              ? trajectory::grip_desired_speed_mps(pm.profile, c.speed, c.grip, s.progress.next,
                                                   ref.distance_to_next_m, e.position_sigma_m)
              : trajectory::desired_speed_mps(pm.profile, c.speed, s.progress.next,
                                              ref.distance_to_next_m);
      out.desired_speed_mps = desired;
      if (!in.gate.driving_allowed) {
        // Engaged but not allowed to drive (safety Ready, or tripped): never throttle, and stop.
        controllers::throttle_pid_reset(s.throttle_pid);
        cmd.brake =
            e.speed_mps < c.stop_speed_mps ? c.hold_brake_fraction : stop_brake(c, s, e, dt_s);
        break;
      }
      s.longitudinal_ff = longitudinal_ff(c, pm, s, ref, e, desired);
      cmd.brake =
          std::clamp(controllers::brake_pid_step(c.brake, s.brake_pid, desired, e.speed_mps, dt_s) +
                         s.longitudinal_ff.brake,
                     0.0, c.brake.pid.out_max);
      if (cmd.brake > 0.0) {
        controllers::throttle_pid_reset(s.throttle_pid);
      } else {
        cmd.throttle = std::clamp(
            controllers::throttle_pid_step(c.throttle, s.throttle_pid, desired, e.speed_mps, dt_s) +
                s.longitudinal_ff.throttle,
            0.0, c.throttle.out_max);
      }
      break;
    }
    case ControlMode::stopping: {
      if (ref.valid) s.steering = lateral(c, s, m, ref, e, dt_s);
      controllers::throttle_pid_reset(s.throttle_pid);
      cmd.brake = stop_brake(c, s, e, dt_s);
      if (e.speed_mps < c.stop_speed_mps) {
        s.mode = ControlMode::holding;
        cmd.brake = std::max(cmd.brake, c.hold_brake_fraction);
      }
      break;
    }
    case ControlMode::idle:
    case ControlMode::holding:
      s.steering = centre(c, s.steering, dt_s);
      cmd.brake = c.hold_brake_fraction;
      break;
    case ControlMode::emergency:
      s.steering = centre(c, s.steering, dt_s);
      cmd.brake = 1.0;
      break;
  }
  cmd.steering = s.steering;
  // Default-deny: no throttle outside Following under a Driving safety state.
  if (s.mode != ControlMode::following || !in.gate.driving_allowed) cmd.throttle = 0.0;
  if (cmd.brake > 0.0) cmd.throttle = 0.0;

  out.command = cmd;
  out.mode = s.mode;
  out.emergency_request = s.mode == ControlMode::emergency;
  out.emergency_reasons = s.latched_reasons;
  out.finished = s.progress.finished;
  out.next_waypoint = s.progress.next;
  out.laps = s.progress.laps;
  out.bearing_rad = ref.bearing_rad;
  out.cross_track_m = ref.cross_track_m;
  return out;
}

void acknowledge_emergency(ControlState& s) noexcept {
  if (s.mode != ControlMode::emergency) return;
  s.mode = ControlMode::holding;
  s.latched_reasons = 0;
}

}  // namespace fsae::control
