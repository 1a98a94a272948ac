#pragma once
// The [control.*] parameters, declared once (config/README.md), and the plain, trivially
// copyable ControlConfig the loop uses, built from them with the checks that span several keys.

#include <string>

#include "config/params.hpp"
#include "config/vehicle_geometry.hpp"
#include "control/controllers/pid.hpp"
#include "control/controllers/stanley.hpp"
#include "control/localisation/landmark_offset.hpp"
#include "control/map/recorder.hpp"
#include "control/supervision/supervisor.hpp"
#include "control/trajectory/progress.hpp"
#include "control/trajectory/grip_speed.hpp"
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

struct ThrottleParams {
  double kp;
  double ki;
  double kd;
  double max;
  double rate_limit_per_s;
};

struct BrakeParams {
  double kp;
  double ki;
  double kd;
  double deadband_mps;
  double max;
  double rate_limit_per_s;
  double hold;
  double stop_speed_mps;
};

const config::Section<TrajectoryParams>& trajectory_section();
const config::Section<SteeringParams>& steering_section();
const config::Section<StanleyParams>& stanley_section();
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
  // Issue 17 item 3: the speed rule and the car it plans for (control/trajectory/grip_speed).
  trajectory::GripSpeedParams grip;
  racing::CarLimits car;
};

// Writes the defaults into `p` and binds every section to it (p must outlive the loader).
void bind_control_params(config::Loader& loader, ControlParams& p);
[[nodiscard]] ControlParams default_control_params();

enum class LateralController { heading_pid, stanley };

struct ControlConfig {
  trajectory::ProgressConfig progress;
  trajectory::ReferenceConfig reference;
  trajectory::SpeedConfig speed;
  LateralController lateral;
  controllers::PidConfig steering;
  controllers::StanleyConfig stanley;
  double front_axle_m;
  controllers::PidConfig throttle;
  controllers::BrakePidConfig brake;
  double hold_brake;
  double stop_speed_mps;
  supervision::SupervisionConfig supervision;
  trajectory::GripSpeedConfig grip;
  racing::CarLimits car;
};

// Checks the rules that involve several keys; the error names them. Throws nothing.
[[nodiscard]] map::Status make_control_config(const ControlParams& p, ControlConfig& out);

}  // namespace fsae::control
