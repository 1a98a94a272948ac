#include "car/app/safety_link_params.hpp"

namespace fsae::car {

const config::Section<SafetyLinkParams>& safety_link_section() {
  using P = SafetyLinkParams;
  static const config::Section<P> section{
      "safety_link",
      {
          // Empty by default so that a jitter run on a laptop needs no watchdog; on the car it
          // is the watchdog's watchdog.shm_name (/fsae_safety by default).
          config::text("shm_name", &P::shm_name, "", {},
                       "Watchdog segment to write the control heartbeat into (\"\" = none)"),
          config::real("attach_wait_s", &P::attach_wait_s, "s", 0.0, 60.0, 5.0,
                       "How long start-up waits for the watchdog to create the segment"),
      }};
  return section;
}

}  // namespace fsae::car
