#pragma once
// fsae-sim's I/O shell around SimWorld: GPS, IMU and low-level Arduino on ptys, the IBEO on a
// TCP server (its own thread, so a ray cast never delays the 1 ms tick), the safety hardware
// on the simulated GPIO bank, the control socket, DIR/devices.json and the 100 Hz truth CSV,
// paced in real time with the wake-up latency measured (rt::LoopAccounting).

#include <atomic>
#include <filesystem>
#include <string>

#include "drivers/gpio/gpio_params.hpp"
#include "sim/scenario/scenario.hpp"
#include "sim/world/human_driver.hpp"
#include "sim/world/safety_hardware.hpp"

namespace fsae::sim::app {

struct RunOptions {
  std::filesystem::path scenario;
  std::filesystem::path run_dir;
  int lidar_port = -1;  // -1: the scenario's [lidar] port
  std::string lidar_address = "127.0.0.1";
  double duration_s = 0;  // 0: until stopped
  int rt_priority = 60;   // SCHED_FIFO for the 1 ms loop; 0 keeps SCHED_OTHER
  drivers::gpio::GpioParams gpio;
  SafetyHardwareParams safety;
  HumanDriverParams driver;
  VehicleParams vehicle;
};

// Blocks until stop is set, "ctl quit" or the duration ends. Returns the exit code; start-up
// errors throw (ScenarioError, std::runtime_error, drivers::gpio::GpioError).
int run_simulator_blocking(const RunOptions& options, const std::atomic<bool>& stop);

}  // namespace fsae::sim::app
