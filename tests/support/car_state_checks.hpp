#pragma once
// What the process tests wait for in the car's state JSON (car/client/state_json.cpp: as
// `fsae-control ctl status` prints it and the control segment's reader gives it), and how much
// longer they wait in a sanitized build. One definition for tests/car_app, tests/operator and
// tests/real_run, which each had their own.

#include <nlohmann/json.hpp>

namespace fsae::test {

// Sanitized builds run every process several times slower: the waits scale, the checks do not.
#if defined(__SANITIZE_THREAD__) || defined(__SANITIZE_ADDRESS__)
inline constexpr int kSlow = 5;
#else
inline constexpr int kSlow = 1;
#endif

// GPS, IMU, lidar and low-level link all streaming (false for no state or a malformed one).
inline bool every_device_streaming(const nlohmann::json& state) {
  if (!state.is_object() || !state.contains("device_health")) return false;
  const nlohmann::json& health = state["device_health"];
  for (const char* d : {"gps", "imu", "lidar", "lowlevel"}) {
    if (!health.contains(d) || health[d] != "streaming") return false;
  }
  return true;
}

// The estimate is initialised and fresh: recording and driving start from it.
inline bool estimate_ready(const nlohmann::json& state) {
  return state.is_object() && state.contains("estimate_stale") && state["estimate_stale"] == false;
}

}  // namespace fsae::test
