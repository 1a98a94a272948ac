#pragma once
// The whole simulated car in one pure object: vehicle, low-level Arduino, GPS, IMU, IBEO and
// safety hardware, wired as on the car and driven by one time argument. fsae-sim wraps it in
// ptys, a TCP server and shared-memory GPIO; tests and closed-loop benchmarks use it
// directly, faster than real time, exchanging the same bytes.
//
// step_to(now) runs 1 ms ticks: the safety hardware reads the supervisor's lines, the Arduino
// runs its loops, the vehicle advances (unless paused) with the Arduino's actuator targets,
// the safety hardware's brake and the trip relay, the truth history gets a sample, and every device
// appends what it sends to its output buffer (take_*_output()).

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "sim/devices/geodesy.hpp"
#include "sim/devices/gps_emulator.hpp"
#include "sim/devices/ibeo_emulator.hpp"
#include "sim/devices/lowlevel_firmware.hpp"
#include "sim/devices/xsens_emulator.hpp"
#include "sim/scenario/scenario.hpp"
#include "sim/vehicle/vehicle_model.hpp"
#include "sim/world/human_driver.hpp"
#include "sim/world/safety_hardware.hpp"

namespace fsae::sim {

enum class Device : std::uint8_t { gps, imu, lowlevel, lidar };

struct TruthRow {  // one line of the truth CSV
  double time_s = 0;
  double east_m = 0, north_m = 0, up_m = 0;
  double lat_deg = 0, lon_deg = 0;
  double heading_deg = 0;  // compass
  double vx_mps = 0, vy_mps = 0, yaw_rate_radps = 0;
  double steer_rad = 0, throttle_frac = 0, brake_frac = 0;
  bool drive_power = false, brake_applied = false, ebrake_latched = false;
  bool watchdog_tripped = false, alarm = false, paused = false;
  bool human_driver = false;  // a person at the wheel (the Arduino's targets not obeyed)
};

class SimWorld {
 public:
  static constexpr std::int64_t kTickNs = 1'000'000;

  // inline_lidar: poll the IBEO on this thread (tests, benchmarks); fsae-sim runs it on its
  // own thread from truth_snapshot() so a 5 ms ray cast never delays the 1 ms tick.
  SimWorld(const Scenario& scenario, const SafetyHardwareParams& safety, bool inline_lidar);
  SimWorld(const SimWorld&) = delete;  // the IBEO holds a reference to scenario_.track
  SimWorld& operator=(const SimWorld&) = delete;

  void power_on(std::int64_t now_ns);  // boots the Arduino and the IMU
  void step_to(std::int64_t now_ns);

  void receive(Device device, std::span<const std::uint8_t> bytes);
  // Moves what a device has sent since the last call into out (cleared first).
  void take_output(Device device, std::string& out);

  void set_supervisor_lines(const SupervisorLines& lines) { lines_ = lines; }
  // The Arduino reset a USB open causes.
  void reset_lowlevel();

  // Operator controls (fsae-sim ctl).
  void set_paused(bool paused) { paused_ = paused; }
  void teleport(double east_m, double north_m, double yaw_rad);
  void gps_outage(double duration_s);
  void gps_glitch(double duration_s, double east_m, double north_m);
  void lidar_error(const IbeoRegisters& registers);
  void lowlevel_sensor_fault(bool on) { lowlevel_.set_steering_sensor_fault(on); }
  void lowlevel_driver_fault(bool on) { lowlevel_.set_steering_driver_fault(on); }
  // A person at the wheel (HumanDriver): `driver on SPEED` / `driver off`. The parameters
  // default to [sim.driver]'s; configure before the first driver_on. driver_on throws
  // std::invalid_argument for a speed out of range or a scenario without a track.
  void configure_driver(const HumanDriverParams& params);
  void driver_on(double speed_mps);
  void driver_off() { human_.stop_and_let_go(); }
  // Parses and applies a `driver ...` control word (the ctl handler's and the tests' entry).
  void driver_command(std::span<const std::string> words);
  [[nodiscard]] const HumanDriver& human_driver() const { return human_; }

  [[nodiscard]] TruthRow truth_row() const;
  // The rows taken every kTruthPeriodNs of simulated time since the last call (so a late
  // real-time cycle that runs several ticks at once still logs each 10 ms).
  void take_truth_rows(std::vector<TruthRow>& out);
  static constexpr std::int64_t kTruthPeriodNs = 10'000'000;
  [[nodiscard]] const TruthHistory& truth() const { return history_; }
  [[nodiscard]] std::int64_t now_ns() const { return now_ns_; }
  [[nodiscard]] const VehicleModel& vehicle() const { return vehicle_; }
  [[nodiscard]] const LowLevelFirmware& lowlevel() const { return lowlevel_; }
  [[nodiscard]] const SafetyHardware& safety() const { return safety_; }
  [[nodiscard]] const GpsEmulator& gps() const { return gps_; }
  [[nodiscard]] const XsensEmulator& imu() const { return imu_; }
  [[nodiscard]] IbeoEmulator& lidar() { return *lidar_; }
  [[nodiscard]] const Scenario& scenario() const { return scenario_; }
  [[nodiscard]] const Datum& datum() const { return datum_; }

 private:
  void tick(std::int64_t t_ns);
  [[nodiscard]] Truth make_truth() const;

  Scenario scenario_;
  Datum datum_;
  VehicleModel vehicle_;
  LowLevelFirmware lowlevel_;
  GpsEmulator gps_;
  XsensEmulator imu_;
  std::unique_ptr<IbeoEmulator> lidar_;
  SafetyHardware safety_;
  HumanDriverParams driver_params_;
  HumanDriver human_;
  TruthHistory history_;
  SupervisorLines lines_;
  bool inline_lidar_;
  bool paused_ = false;
  std::int64_t now_ns_ = 0;
  std::string gps_out_, imu_out_, lowlevel_out_, lidar_out_;
  std::vector<TruthRow> truth_rows_;
  ActuatorInputs inputs_;
};

}  // namespace fsae::sim
