#pragma once
// The three loops of the paper (§5), correctly normalised. The original's mbed PID mapped
// zero error onto the bottom of its output range (full left steering, full brake) and relied on
// integral wind-up to centre (research/original-system.md §5.2); here zero error with a zero
// integral gives zero output. Config and State are separate; the terms of the last step are
// kept in State for logging.

namespace fsae::control::controllers {

struct PidConfig {
  double kp;  // output per unit error
  double ki;  // output per unit error per second
  double kd;  // output per unit measurement rate (derivative on the measurement)
  double out_min;
  double out_max;
  double rate_limit_per_s;  // largest output change per second; 0 = none
};

struct PidState {
  double integral = 0.0;  // the integral term itself (ki folded in), in output units
  double output = 0.0;
  bool primed = false;
  double p_term = 0.0;
  double i_term = 0.0;
  double d_term = 0.0;
  bool saturated = false;
};

// Positional PID: u = kp e + I - kd dpv/dt, clamped and rate-limited. Anti-windup by
// conditional integration: the integral does not grow while the output is held at a limit (of
// range or rate) in the direction the error pushes. Derivative on the measurement, so a step of
// the setpoint gives no kick. dt_s <= 0 holds the previous output.
double pid_step(const PidConfig& c, PidState& s, double error, double measurement_rate,
                double dt_s);

void pid_reset(PidState& s, double output = 0.0);

// Heading to steering (normalised, -1 full left .. +1 full right). The error is wrapped to
// [-pi, pi) so the car always turns the short way; the measurement rate is the wrapped heading
// change, so crossing north is not a 2 pi spike in the derivative.
struct HeadingPidState {
  PidState pid;
  double last_heading_rad = 0.0;
  bool has_heading = false;
};
double heading_pid_step(const PidConfig& c, HeadingPidState& s, double bearing_rad,
                        double heading_rad, double dt_s);

// Brake (0..1), acting only on overspeed: while speed <= desired + deadband it is released and
// its integral cleared, so it brakes only until the speeds match (paper §5).
struct BrakePidConfig {
  PidConfig pid;
  double deadband_mps;
};
struct BrakePidState {
  PidState pid;
  double last_speed_mps = 0.0;
  bool has_speed = false;
};
double brake_pid_step(const BrakePidConfig& c, BrakePidState& s, double desired_mps,
                      double speed_mps, double dt_s);

// The paper's incremental throttle (§5): the PID gives a change that is added to the current
// throttle, which must settle at a non-zero value. In velocity form,
// du = kp de + ki e dt - kd d(dpv/dt), so the integral is the throttle itself and clamping it is
// the anti-windup. out_min/out_max bound the throttle (0..1), rate_limit_per_s its change.
struct ThrottlePidState {
  double throttle = 0.0;
  double last_error = 0.0;
  double last_speed_rate = 0.0;
  double last_speed_mps = 0.0;
  bool primed = false;
  double increment = 0.0;
};
double throttle_pid_step(const PidConfig& c, ThrottlePidState& s, double desired_mps,
                         double speed_mps, double dt_s);
void throttle_pid_reset(ThrottlePidState& s);

}  // namespace fsae::control::controllers
