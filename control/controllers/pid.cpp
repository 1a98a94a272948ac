#include "control/controllers/pid.hpp"

#include <algorithm>
#include <cmath>

#include "control/controllers/angle.hpp"

namespace fsae::control::controllers {

namespace {

double rate_limit(double previous, double wanted, double limit_per_s, double dt_s) {
  if (limit_per_s <= 0.0) return wanted;
  const double step = limit_per_s * dt_s;
  return std::clamp(wanted, previous - step, previous + step);
}

}  // namespace

void pid_reset(PidState& s, double output) {
  s = PidState{};
  s.output = output;
}

double pid_step(const PidConfig& c, PidState& s, double error, double measurement_rate,
                double dt_s) {
  if (!(dt_s > 0.0) || !std::isfinite(error) || !std::isfinite(measurement_rate)) {
    return s.output;
  }
  const double previous = s.primed ? s.output : 0.0;
  s.p_term = c.kp * error;
  s.d_term = -c.kd * measurement_rate;
  const double candidate_i = s.integral + c.ki * error * dt_s;
  auto shape = [&](double i_term) {
    const double raw = s.p_term + i_term + s.d_term;
    return rate_limit(previous, std::clamp(raw, c.out_min, c.out_max), c.rate_limit_per_s, dt_s);
  };
  double out = shape(candidate_i);
  const double raw = s.p_term + candidate_i + s.d_term;
  // Held at a limit and the error pushes further into it: keep the old integral.
  const bool held = out != raw;
  const bool pushing = (raw > out && error > 0.0) || (raw < out && error < 0.0);
  if (held && pushing) {
    out = shape(s.integral);
  } else {
    s.integral = candidate_i;
  }
  s.i_term = s.integral;
  s.saturated = held;
  s.output = out;
  s.primed = true;
  return out;
}

double heading_pid_step(const PidConfig& c, HeadingPidState& s, double bearing_rad,
                        double heading_rad, double dt_s) {
  const double error = wrap_pi(bearing_rad - heading_rad);
  double rate = 0.0;
  if (s.has_heading && dt_s > 0.0) rate = wrap_pi(heading_rad - s.last_heading_rad) / dt_s;
  s.last_heading_rad = heading_rad;
  s.has_heading = true;
  return pid_step(c, s.pid, error, rate, dt_s);
}

double brake_pid_step(const BrakePidConfig& c, BrakePidState& s, double desired_mps,
                      double speed_mps, double dt_s) {
  double rate = 0.0;
  if (s.has_speed && dt_s > 0.0) rate = (speed_mps - s.last_speed_mps) / dt_s;
  s.last_speed_mps = speed_mps;
  s.has_speed = true;
  const double overspeed = speed_mps - desired_mps - c.deadband_mps;
  if (!(overspeed > 0.0)) {
    // Released, through the rate limit so the release is as smooth as the application.
    const double previous = s.pid.output;
    pid_reset(s.pid, 0.0);
    s.pid.output = dt_s > 0.0 ? rate_limit(previous, 0.0, c.pid.rate_limit_per_s, dt_s) : 0.0;
    s.pid.primed = true;
    return s.pid.output;
  }
  // Reverse-acting (the error grows with the measurement), so the measurement rate goes in
  // negated: a speed already falling under the brake eases it, which damps the loop.
  return pid_step(c.pid, s.pid, overspeed, -rate, dt_s);
}

void throttle_pid_reset(ThrottlePidState& s) {
  s = ThrottlePidState{};
}

double throttle_pid_step(const PidConfig& c, ThrottlePidState& s, double desired_mps,
                         double speed_mps, double dt_s) {
  if (!(dt_s > 0.0) || !std::isfinite(speed_mps) || !std::isfinite(desired_mps)) {
    return s.throttle;
  }
  const double error = desired_mps - speed_mps;
  const double speed_rate = s.primed ? (speed_mps - s.last_speed_mps) / dt_s : 0.0;
  double du = c.ki * error * dt_s;
  if (s.primed) {
    du += c.kp * (error - s.last_error) - c.kd * (speed_rate - s.last_speed_rate);
  }
  const double wanted = std::clamp(s.throttle + du, c.out_min, c.out_max);
  const double next = rate_limit(s.throttle, wanted, c.rate_limit_per_s, dt_s);
  s.increment = next - s.throttle;
  s.throttle = next;
  s.last_error = error;
  s.last_speed_rate = speed_rate;
  s.last_speed_mps = speed_mps;
  s.primed = true;
  return s.throttle;
}

}  // namespace fsae::control::controllers
