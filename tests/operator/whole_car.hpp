#pragma once
// The whole car as tests/mission runs it (fsae-sim, fsae-watchdog, fsae-control,
// fsae-basestation; CarRig arms it and gives GO) with fsae-operator's Rig on it: shared by the
// driving tests (driving_test.cpp) and the joystick's (joystick_test.cpp).
#include <cstdio>
#include <string>
#include <vector>

#include "tests/mission/car_rig.hpp"
#include "tests/operator/operator_rig.hpp"

namespace fsae::op::test {

struct WholeCar {
  WholeCar()
      : settings(relaxed(
            mission::make_run_settings(op.dir() / "car", "config/scenarios/paper-loop.toml"))),
        car(binaries(), settings) {}
  // The timeouts the mission's functional run relaxes (tests/mission/mission_main.cpp): these
  // tests judge the operator and what the car does, and a loaded machine (a sanitizer build
  // beside them) stalls a loop past the 0.1 s simulated hardware watchdog or read-back
  // debounce: hardware_mismatch, seen mid-test with the load average at 10 (2026-12-20).
  // The timeouts themselves are judged by tests/safety and scripts/fault-inject.
  static mission::RunSettings relaxed(mission::RunSettings s) {
    s.watchdog_sets.push_back("safety.control_timeout_s=0.1");
    s.sim_sets.push_back("sim.safety.watchdog_timeout_s=0.3");
    s.watchdog_sets.push_back("safety.readback_debounce_s=0.3");
    return s;
  }
  static mission::Binaries binaries() {
    const std::string bin = FSAE_BIN_DIR;
    return {bin + "/fsae-sim", bin + "/fsae-watchdog", bin + "/fsae-basestation",
            bin + "/fsae-control", ""};
  }
  std::vector<std::string> operator_sets() const {
    return {"operator.safety_shm_name=" + settings.safety_shm,
            "operator.run_dir_root=" + mission::control_run_root(settings).string()};
  }
  // CarRig's arming sequence; a loaded machine can trip the simulated hardware's read-back
  // (hardware_mismatch) during it, so it is tried three times, each failure printed.
  bool arm() {
    for (int attempt = 1; attempt <= 3; ++attempt) {
      if (car.to_driving()) return true;
      std::printf("arming attempt %d failed: %s\n", attempt, car.why().c_str());
    }
    return false;
  }
  Rig op;
  mission::RunSettings settings;
  mission::CarRig car;
};

}  // namespace fsae::op::test
