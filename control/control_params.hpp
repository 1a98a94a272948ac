#pragma once
// The [control.*] parameters, declared once (config/README.md), and the plain, trivially
// copyable ControlConfig the loop uses, built from them with the checks that span several keys.

#include <string>

#include "config/params.hpp"
#include "config/vehicle_dynamics.hpp"
#include "config/vehicle_geometry.hpp"
#include "control/controllers/longitudinal_ff.hpp"
#include "control/controllers/lqr_lateral.hpp"
#include "control/controllers/pid.hpp"
#include "control/controllers/stanley.hpp"
#include "control/localisation/landmark_offset.hpp"
#include "control/map/recorder.hpp"
#include "control/supervision/emergency_causes.hpp"
#include "control/trajectory/grip_speed.hpp"
#include "control/trajectory/progress.hpp"
#include "control/trajectory/reference.hpp"
#include "control/trajectory/speed_profile.hpp"

namespace fsae::control {

struct TrajectoryParams {
  double waypoint_radius_m;
  double pass_capture_m;
  int spline_waypoints;
  double lookahead_m;
};

struct SteeringParams {
  std::string controller;
  double kp;
  double ki;
  double kd;
  double rate_limit_per_s;
  double max_steer_angle_deg;
};

struct StanleyParams {
  double gain_per_s;
  double softening_mps;
  // From [vehicle] (config/vehicle_geometry.hpp), declared once there; car/cycle sets them.
  double front_axle_m = config::default_vehicle_geometry().front_axle_from_antenna_m();
  double heading_gain;
  double yaw_rate_gain_s;
  double wheelbase_m = config::default_vehicle_geometry().wheelbase_m;
  double feedforward_gain;
};

// [control.lqr]: the LQR's design choices (weights, feed-forward, gain table; controllers/
// lqr_design.hpp). Its model's car (mass, inertia, stiffnesses, servo lag) is [vehicle.dynamics]
// and its geometry [vehicle], both declared once in config/ and read by the simulator too.
struct LqrParams {
  double lateral_error_m;
  double lateral_rate_mps;
  double heading_error_rad;
  double heading_rate_radps;
  double steer_rad;
  double steer_lateral_accel_mps2;
  double max_approach_rad;
  double feedforward_gain;
  double preview_s;
  double min_speed_mps;
  double speed_step_mps;
  double design_step_s;
  double wheelbase_m = config::default_vehicle_geometry().wheelbase_m;
  double cg_to_front_m = config::default_vehicle_geometry().cg_to_front_m;
  // The centre of mass (the model's point) ahead of the estimate's point, the antenna.
  double cg_from_antenna_m = -config::default_vehicle_geometry().antenna_x_m;
};

struct ThrottleParams {
  double kp;
  double ki;
  double kd;
  double max_fraction;  // of full throttle
  double rate_limit_per_s;
};

struct BrakeParams {
  double kp;
  double ki;
  double kd;
  double deadband_mps;
  double max_fraction;  // of full brake
  double rate_limit_per_s;
  double hold_fraction;  // of full brake
  double stop_speed_mps;
};

const config::Section<TrajectoryParams>& trajectory_section();
const config::Section<SteeringParams>& steering_section();
const config::Section<StanleyParams>& stanley_section();
const config::Section<LqrParams>& lqr_section();
const config::Section<trajectory::SpeedConfig>& speed_section();
const config::Section<ThrottleParams>& throttle_section();
const config::Section<BrakeParams>& brake_section();
const config::Section<supervision::SupervisionConfig>& supervision_section();
const config::Section<map::RecorderConfig>& recording_section();
const config::Section<localisation::LandmarkOffsetConfig>& landmarks_section();

// Every [control.*] table in one place, so an executable binds them with one call.
struct ControlParams {
  TrajectoryParams trajectory;
  SteeringParams steering;
  StanleyParams stanley;
  trajectory::SpeedConfig speed;
  ThrottleParams throttle;
  BrakeParams brake;
  supervision::SupervisionConfig supervision;
  map::RecorderConfig recording;
  localisation::LandmarkOffsetConfig landmarks;
  // Last, so the aggregate initialisers of the fields before them keep their places.
  LqrParams lqr;
  // Issue 17 item 3: the speed rule (control/trajectory/grip_speed).
  trajectory::GripSpeedParams grip;
  // [vehicle.dynamics] (config/vehicle_dynamics.hpp): the car the grip rule plans for and the
  // LQR's model, the figures the simulator's car is built from.
  config::VehicleDynamics dynamics;
  // The speed profile's acceleration fed forward into throttle and brake (controllers/).
  controllers::LongitudinalFfConfig longitudinal;
};

// Writes the defaults into `p` and binds every section to it (p must outlive the loader).
void bind_control_params(config::Loader& loader, ControlParams& p);
[[nodiscard]] ControlParams default_control_params();

// The car control plans for (the grip rule, the racing line's turning circle): [vehicle.dynamics]
// with [vehicle]'s wheelbase.
[[nodiscard]] racing::CarLimits control_car(const ControlParams& p);

enum class LateralController { heading_pid, stanley, lqr };

struct ControlConfig {
  trajectory::ProgressConfig progress;
  trajectory::ReferenceConfig reference;
  trajectory::SpeedConfig speed;
  LateralController lateral;
  controllers::PidConfig steering;
  controllers::StanleyConfig stanley;
  double front_axle_m;
  controllers::LqrConfig lqr;  // the gain table, designed by make_control_config
  double cg_from_antenna_m;
  double lqr_preview_s;
  controllers::PidConfig throttle;
  controllers::BrakePidConfig brake;
  double hold_brake_fraction;
  double stop_speed_mps;
  supervision::SupervisionConfig supervision;
  trajectory::GripSpeedConfig grip;
  racing::CarLimits car;  // [vehicle.dynamics] with [vehicle]'s wheelbase (trajectory::car_limits)
  controllers::LongitudinalFfConfig longitudinal;
};

// Checks the rules that involve several keys; the error names them. Designs the LQR's gain
// table (allocates, ~ms: call it when parameters are loaded, never from the loop). Throws nothing.
[[nodiscard]] map::Status make_control_config(const ControlParams& p, ControlConfig& out);

}  // namespace fsae::control
