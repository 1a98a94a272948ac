#pragma once
// The whole car as tests/mission runs it (fsae-sim, fsae-watchdog, fsae-control,
// fsae-basestation; CarRig arms it and gives GO) with fsae-operator's Rig on it: shared by the
// driving tests (driving_test.cpp) and the joystick's (joystick_test.cpp).
#include <cstdio>
#include <string>
#include <vector>

#include "tests/mission/car_rig.hpp"
#include "tests/operator/operator_rig.hpp"
#include "tests/support/relaxed_timeouts.hpp"

namespace fsae::op::test {

struct WholeCar {
  WholeCar()
      : settings(relaxed(
            mission::make_run_settings(op.dir() / "car", "config/scenarios/paper-loop.toml"))),
        car(binaries(), settings) {}
  // The timeouts the mission's functional run relaxes, from their one source (why:
  // tests/support/relaxed_timeouts.json): these tests judge the operator and what the car does.
  static mission::RunSettings relaxed(mission::RunSettings s) {
    for (std::string& set : fsae::test::relaxed_timeout_sets("fsae-watchdog"))
      s.watchdog_sets.push_back(std::move(set));
    for (std::string& set : fsae::test::relaxed_timeout_sets("fsae-sim"))
      s.sim_sets.push_back(std::move(set));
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
