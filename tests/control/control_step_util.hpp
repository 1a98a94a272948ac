#pragma once
// Shared set-up for the control-step tests: a map, a config and a healthy input.

#include <memory>

#include "control/control_step.hpp"

namespace fsae::control::test {

inline ControlConfig default_config() {
  ControlConfig c;
  (void)make_control_config(default_control_params(), c);
  return c;
}

// Waypoints north along east = 0 every 5.5 m, starting 5.5 m ahead of the origin.
inline std::unique_ptr<PreparedMap> north_route(std::size_t n, const ControlConfig& c) {
  auto m = std::make_unique<map::Map>();
  m->has_datum = true;
  for (std::size_t i = 0; i < n; ++i) {
    m->waypoints[m->waypoint_count++] = {{0.0, 5.5 * static_cast<double>(i + 1)}, 0.0};
  }
  auto pm = std::make_unique<PreparedMap>();
  prepare_map(*m, c.speed, *pm);
  return pm;
}

inline ControlInput healthy(std::int64_t now_ns, map::EnuPoint at, double speed_mps = 0.0) {
  ControlInput in;
  in.now_ns = now_ns;
  in.estimate = {now_ns, at, 0.0, speed_mps, false};
  in.sensors = {false, false, false};
  in.gate.driving_allowed = true;
  in.engage = true;
  return in;
}

constexpr std::int64_t kMs = 1'000'000;

}  // namespace fsae::control::test
