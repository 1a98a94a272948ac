#pragma once
// The simulated car driven in-process, faster than real time, for the benchmarks and the
// closed-loop tests: SimWorld's devices speak their wire protocols, and everything they send is
// decoded by OUR parsers (the Xsens configured by our configurator over the same bytes, the GPS
// epochs by drivers/nmea's assembler) into the drivers' messages, stamped with the tick that
// read them, as fsae-control's readers would. The car is driven by a "ghost driver" that sees
// the true pose (pure pursuit on the track's centre line, a speed schedule through the Arduino
// protocol), so the motion does not depend on the estimators being measured, or by whoever
// sets DriveEvents::driver (the control cycle, tests/car/sim_cycle.hpp).

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "drivers/ibeo/ibeo_parser.hpp"
#include "drivers/lowlevel/lowlevel_encoder.hpp"
#include "drivers/lowlevel/lowlevel_parser.hpp"
#include "drivers/nmea/gps_epoch.hpp"
#include "drivers/nmea/nmea_parser.hpp"
#include "drivers/xsens/xsens_configurator.hpp"
#include "drivers/xsens/xsens_parser.hpp"
#include "estimation/frames/geo_frame.hpp"
#include "sim/world/sim_world.hpp"

namespace fsae::bench {

// Piecewise-constant target speed: (from_s, speed_mps), in time order.
using SpeedSchedule = std::vector<std::pair<double, double>>;

struct DriveEvents {
  // The driver: called every 50 ms (the original host's period) with the command to send; when
  // it returns false, or is not set, the ghost driver drives.
  std::function<bool(std::int64_t now_ns, drivers::lowlevel::ActuatorCommand& out)> driver;
  // Each message as decoded, its rx_time_ns the tick that read it.
  std::function<void(const drivers::nmea::GpsEpoch&, const sim::GpsFixRecord&)> on_gps;
  std::function<void(const drivers::xsens::XsensData&)> on_imu;
  std::function<void(const drivers::ibeo::IbeoScan&)> on_scan;
  // The IBEO's object list after each scan (with_lidar only).
  std::function<void(const drivers::ibeo::IbeoObjectList&)> on_objects;
  std::function<void(const drivers::lowlevel::Status&)> on_lowlevel;
  std::function<void(std::int64_t now_ns)> every_10ms;
};

class SimDrive {
 public:
  // with_lidar: ray cast the IBEO's scans (about 3 ms each); without, the run is ~100x faster.
  SimDrive(const sim::Scenario& scenario, SpeedSchedule schedule, bool with_lidar = true);

  // Runs 1 ms ticks up to end_ns, calling the events as the decoded messages arrive.
  void run_until(std::int64_t end_ns, const DriveEvents& events);

  [[nodiscard]] const sim::SimWorld& world() const { return world_; }
  // The scenario's datum frame (the simulator's ENU).
  [[nodiscard]] const estimation::GeoFrame& frame() const { return frame_; }
  // The road-wheel angle now, clockwise (right) positive, as the low-level feedback gives it.
  [[nodiscard]] double steer_right_rad() const { return -world_.vehicle().state().steer_rad; }
  [[nodiscard]] bool imu_configured() const { return configurator_.done(); }

 private:
  void drive(std::int64_t now_ns, const DriveEvents& events);
  [[nodiscard]] drivers::lowlevel::ActuatorCommand ghost_command(std::int64_t now_ns) const;
  [[nodiscard]] double target_speed(double t_s) const;

  sim::SimWorld world_;
  SpeedSchedule schedule_;
  estimation::GeoFrame frame_;
  drivers::nmea::GpsEpochAssembler gps_;
  drivers::nmea::Parser nmea_;
  drivers::xsens::XsensDeviceSetup setup_;
  drivers::xsens::XsensConfigurator configurator_;
  drivers::xsens::XsensParser xsens_;
  drivers::ibeo::IbeoParser ibeo_;
  drivers::lowlevel::Parser lowlevel_;
  drivers::ibeo::IbeoScan scan_;
  drivers::ibeo::IbeoObjectList objects_;
  std::string buf_;
  bool alive_ = false;
};

// The true edges of the road at a point `forward_m` ahead of the lidar, measured perpendicular
// to the car: distances to the left and to the right edge, and whether the lidar can see each
// (an obstacle between them, such as a car parked against the kerb, hides the edge: no lidar
// can measure it there, so the benchmark does not score it).
struct TrueEdges {
  double left_m = 0, right_m = 0;
  bool left_visible = true, right_visible = true;
};
// `pose` is the car's true pose when the scan was taken (the middle of its rotation).
TrueEdges true_edges(const sim::SimWorld& world, const sim::Truth& pose, double forward_m);

}  // namespace fsae::bench
