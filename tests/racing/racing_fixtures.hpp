#pragma once
// Inputs for the racing tests: the simulator's declared car (through the same adapter
// fsae-laptime uses), a drag-free variant for the analytic cases, circles, and the committed
// scenarios' tracks (read from the repository root, the tests' working directory).

#include <cmath>
#include <numbers>
#include <string>

#include "control/racing/lap_bound.hpp"
#include "sim/scenario/scenario.hpp"
#include "sim/tools/racing_inputs.hpp"

namespace fsae::control::racing::test {

inline CarLimits simulated_car() {
  return sim::tools::car_limits_from(sim::vehicle_section().defaults());
}

// No drag and no rolling resistance: speeds come out of the closed forms.
inline CarLimits frictionless_car() {
  CarLimits c = simulated_car();
  c.drag_area_m2 = 0;
  c.rolling_resistance = 0;
  return c;
}

inline RacingConfig default_racing() {
  return racing_section().defaults();
}

// A circle of radius r, n points, counter-clockwise (left is inside) unless clockwise.
inline TrackInput circle_track(double r, int n, double half_width_m, bool clockwise = false) {
  TrackInput t;
  t.closed = true;
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * std::numbers::pi * i / n * (clockwise ? -1.0 : 1.0);
    t.points.push_back({r * std::cos(a), r * std::sin(a), half_width_m, half_width_m});
  }
  return t;
}

inline sim::Scenario committed_scenario(const std::string& name) {
  return sim::load_scenario("config/scenarios/" + name + ".toml");
}

}  // namespace fsae::control::racing::test
