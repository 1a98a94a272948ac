#include "tests/mission/trips.hpp"

#include <stdexcept>

namespace fsae::mission {

ExpectedTrip expected_trip(const std::string& step) {
  if (step == "STOP") return {"base_stop", "the STOP datagram from the base station"};
  if (step == "fsae-control")
    return {"control_dead", "the watchdog sees the control heartbeat's process gone"};
  if (step == "fsae-watchdog")
    return {kHardwareWatchdog,
            "no supervisor pets the hardware watchdog, so the relay opens and the fail-safe "
            "brake closes"};
  if (step == "fsae-basestation")
    return {"base_link_lost", "no valid base heartbeat within the timeout"};
  if (step == "low-level link")
    return {"control_emergency",
            "fsae-control finds its low-level link stale and requests the emergency"};
  throw std::invalid_argument("expected_trip: no safety step named '" + step + "'");
}

}  // namespace fsae::mission
