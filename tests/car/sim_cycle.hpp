#pragma once
// The control cycle on the simulated car, in-process and faster than real time: what
// fsae-control's loop does, with SimDrive as the readers. Every message SimDrive decodes is
// queued as the reader threads' rings would hold it, and every period (10 ms, the cycle's
// default) the queues are drained into one ControlCycle::step with a fresh Driving watchdog
// status (the simulated supervisor permits driving) and the links streaming. The cycle's raw
// command goes to the simulated Arduino when the ghost does not drive.

#include <cstdint>
#include <functional>
#include <vector>

#include "car/cycle/control_cycle.hpp"
#include "tests/car/sim_drive.hpp"

namespace fsae::car::test {

using bench::DriveEvents;
using bench::SimDrive;

// The simulated car built to [vehicle] (declared once: the car's geometry is the simulator's
// too): wheelbase, centre of mass and lidar mount. Throws for an antenna off the centre of mass,
// where the simulator's GPS cannot be put.
[[nodiscard]] sim::Scenario fitted_scenario(sim::Scenario s, const config::VehicleGeometry& g);

// The cycle's configuration for a scenario: its datum, its lidar's clock and mount pitch.
[[nodiscard]] CycleConfig cycle_config_for(const sim::Scenario& scenario, CycleConfig base);

class SimCycle {
 public:
  // `with_lidar` as SimDrive's; without, the lidar link is absent.
  SimCycle(const sim::Scenario& scenario, bench::SpeedSchedule schedule, const CycleConfig& base,
           bool with_lidar = true);

  // Operator commands for the next step (sent_ns and seq filled in here when 0).
  void send(msg::OperatorCommand c);
  [[nodiscard]] msg::OperatorCommand command(msg::OperatorCommandKind kind) const;
  [[nodiscard]] msg::OperatorCommand set_mode(msg::CarMode m, std::uint16_t laps = 0) const;

  // When true the ghost drives (the cycle's command is not sent); `ghost_brake` stops the car
  // as a person would (a brake of 160/255, the benchmark's since 2026-11).
  bool ghost_drives = true;
  bool ghost_brake = false;

  // Called with each step's inputs just before it (a recorder for replays), and after each
  // step with its time and outputs (the benchmarks' figures).
  std::function<void(std::int64_t now_ns, const CycleInputs& in)> before_step;
  std::function<void(std::int64_t now_ns, const CycleOutputs& out)> after_step;
  DriveEvents extra;
  // When set, each step's compute time (us, steady clock) is appended: benchmark figures.
  std::vector<double>* time_steps =
      nullptr;  // further taps on the decoded messages (called before they are queued)

  void run_until(std::int64_t end_ns);

  [[nodiscard]] ControlCycle& cycle() { return cycle_; }
  [[nodiscard]] SimDrive& drive() { return drive_; }
  [[nodiscard]] const CycleOutputs& last() const { return out_; }
  [[nodiscard]] const CycleConfig& config() const { return config_; }

 private:
  void step(std::int64_t now_ns);

  SimDrive drive_;
  CycleConfig config_;
  ControlCycle cycle_;
  bool with_lidar_;
  std::vector<drivers::nmea::GpsEpoch> gps_;
  std::vector<drivers::xsens::XsensData> imu_;
  std::vector<drivers::ibeo::IbeoScan> scans_;
  std::vector<drivers::ibeo::IbeoObjectList> objects_;
  std::vector<drivers::lowlevel::Status> status_;
  std::vector<msg::OperatorCommand> commands_;
  std::uint32_t seq_ = 0;
  CycleOutputs out_{};
  DriveEvents events_;
};

}  // namespace fsae::car::test
