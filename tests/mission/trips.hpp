#pragma once
// What should have stopped the car at each safety step, written again here from the safety
// design (safety/README.md, docs/architecture.md), independently of the code that trips: the
// mission reads what did (the supervisor's first trip reason, or the simulated hardware's own
// state when the supervisor itself was killed) and checks the two agree. A car that stops for
// the wrong reason is a safety chain that works by accident.

#include <string>

namespace fsae::mission {

class CarRig;

// The step: "STOP", or a KillFigures::process name ("fsae-control", "fsae-watchdog",
// "fsae-basestation", "low-level link").
struct ExpectedTrip {
  const char* reason;  // safety::to_string(TripReason), or kHardwareWatchdog
  const char* why;     // one line: the path that should trip
};
inline constexpr const char* kHardwareWatchdog = "hardware watchdog";
[[nodiscard]] ExpectedTrip expected_trip(const std::string& step);

// What tripped, read after the standstill: the supervisor's first trip reason, or for a killed
// fsae-watchdog (whose status froze at its death) kHardwareWatchdog when the simulated relay
// cut drive power. "none (...)" with the state when nothing tripped. (In kills.cpp, with the
// rig; the rest of this file is pure and unit-tested.)
[[nodiscard]] std::string observed_trip(CarRig& rig, const std::string& step);

}  // namespace fsae::mission
