// fsae-sim: the simulated car on the real wire protocols (issue 4).
//   fsae-sim --scenario FILE --run-dir DIR [--lidar-port N] [--duration S] [--config ...]
//   fsae-sim ctl --run-dir DIR WORDS...     (e.g. "arm 4.5", "gps-outage 3", "status")
#include <CLI/CLI.hpp>
#include <csignal>
#include <cstdio>
#include <iostream>

#include "config/cli.hpp"
#include "drivers/gpio/gpio.hpp"
#include "sim/app/ctl_socket.hpp"
#include "sim/app/sim_runner.hpp"

namespace {
std::atomic<bool> g_stop{false};
void on_signal(int) {
  g_stop.store(true);
}
}  // namespace

int main(int argc, char** argv) {
  using namespace fsae;
  CLI::App app{"fsae-sim: the simulated car (vehicle, GPS, IMU, IBEO, Arduino, safety GPIO)"};
  sim::app::RunOptions options;
  std::string scenario, run_dir;
  app.add_option("--scenario", scenario, "Scenario TOML (config/scenarios/*.toml)");
  app.add_option("--run-dir", run_dir, "Directory for devices.json, truth.csv, ctl.sock");
  app.add_option("--lidar-port", options.lidar_port, "IBEO TCP port (default: the scenario's)")
      ->check(CLI::Range(0, 65535));
  app.add_option("--lidar-address", options.lidar_address, "IBEO listen address");
  app.add_option("--duration", options.duration_s, "Stop after this many seconds (0: run)")
      ->check(CLI::Range(0.0, 1e7));
  app.add_option("--rt-priority", options.rt_priority,
                 "SCHED_FIFO priority of the 1 ms loop (0: normal scheduling)")
      ->check(CLI::Range(0, 99));
  config::CliOptions config_options;
  config::add_config_options(app, config_options);

  auto* ctl = app.add_subcommand("ctl", "Send one command to a running fsae-sim");
  std::string ctl_run_dir;
  std::vector<std::string> words;
  ctl->add_option("--run-dir", ctl_run_dir, "The simulator's run directory")->required();
  ctl->add_option("words", words, "Command and arguments")->required();
  CLI11_PARSE(app, argc, argv);

  if (ctl->parsed()) {
    try {
      const std::string reply = sim::app::ctl_request_blocking(ctl_run_dir + "/ctl.sock", words);
      std::puts(reply.c_str());
      return reply.rfind("error", 0) == 0 ? 1 : 0;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "fsae-sim ctl: %s\n", e.what());
      return 2;
    }
  }

  config::Loader loader;
  loader.bind(drivers::gpio::gpio_section(), options.gpio);
  loader.bind(sim::safety_hardware_section(), options.safety);
  sim::bind_vehicle_params(loader, options.vehicle);
  loader.bind(sim::human_driver_section(), options.driver);
  try {
    if (config::apply_config_options(config_options, loader, std::cout)) return 0;
  } catch (const config::ConfigError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  if (scenario.empty() || run_dir.empty()) {
    std::fprintf(stderr, "fsae-sim: --scenario and --run-dir are required\n");
    return 2;
  }
  if (options.gpio.backend != "sim") {
    std::fprintf(
        stderr, "fsae-sim: drivers.gpio.backend must be \"sim\" (the simulator is the hardware)\n");
    return 2;
  }
  options.scenario = scenario;
  options.run_dir = run_dir;
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  try {
    return sim::app::run_simulator_blocking(options, g_stop);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fsae-sim: %s\n", e.what());
    return 1;
  }
}
