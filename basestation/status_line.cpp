#include "basestation/status_line.hpp"

#include <cstdio>

#include "safety/supervisor.hpp"
#include "safety/trip_reason.hpp"

namespace fsae::basestation {

std::string cause_names(std::uint32_t causes) {
  std::string out;
  for (int i = 1; i < safety::kTripReasonCount; ++i) {
    const auto r = static_cast<safety::TripReason>(i);
    if ((causes & safety::cause_bit(r)) == 0) continue;
    if (!out.empty()) out += "+";
    out += safety::to_string(r);
  }
  return out.empty() ? "-" : out;
}

std::string status_line(const safety::CarStatus& car, const BaseController& base,
                        std::int64_t now_ns, std::int64_t stale_after_ns) {
  std::string line;
  if (!car.received || now_ns - car.received_ns > stale_after_ns) {
    line = "car: no status";
  } else {
    const auto& s = car.last.status;
    char buf[160];
    std::snprintf(buf, sizeof buf, "car: %-9s trip: %s  causes: %s  link: %u.%u%%  rtt: %.1f ms",
                  safety::to_string(static_cast<safety::State>(s.state)),
                  safety::to_string(static_cast<safety::TripReason>(s.trip_reason)),
                  cause_names(s.causes).c_str(), s.link_quality_permille / 10U,
                  s.link_quality_permille % 10U, static_cast<double>(car.rtt_ns) / 1e6);
    line = buf;
    // What the car's safety hardware did (its sense lines), beside what the supervisor says.
    if (!s.readback_wired) {
      line += "  hw: -";
    } else {
      line += s.drive_power_sense ? "  hw: power on" : "  hw: power off";
      line += s.brake_sense ? " brake on" : " brake off";
    }
  }
  line += " | base: ";
  if (base.stopped()) {
    line += "STOP";
  } else {
    line += base.go() ? "GO" : "no-go";
    line += base.arm_enable() ? " arm" : " no-arm";
    line += base.human_on_board() ? " human" : " driverless";
  }
  const Pending p = base.pending(now_ns);
  if (p != Pending::none) line += std::string(" | confirm ") + to_string(p) + "? (y)";
  return line;
}

}  // namespace fsae::basestation
