// Mission::kills: each process (and the low-level cable) killed during a lap, the stopping
// distance from the truth against the braking distance + 2 m.
#include <chrono>
#include <cstdio>
#include <thread>

#include "safety/trip_reason.hpp"
#include "tests/mission/mission.hpp"
#include "tests/mission/trips.hpp"

namespace fsae::mission {

using namespace std::chrono_literals;

std::string observed_trip(CarRig& rig, const std::string& step) {
  if (step == "fsae-watchdog") {
    const CarRig::SimStatus st = rig.sim_status();
    return st.drive_power ? std::string("none (drive power still on)") : kHardwareWatchdog;
  }
  const auto reason = static_cast<safety::TripReason>(rig.status().trip_reason);
  if (reason == safety::TripReason::none) return "none (" + rig.describe() + ")";
  return safety::to_string(reason);
}

void Mission::kills() {
  const char* const names[] = {"fsae-control", "fsae-watchdog", "fsae-basestation",
                               "low-level link"};
  for (int i = 0; i < 4; ++i) {
    const std::string name = names[i];
    progress("kill " + name + " during a lap");
    KillFigures k;
    k.process = name;
    std::string why;
    const double v = start_lap(why);
    if (v < 0) {
      k.note = "set-up: " + why;
      report_.kills.push_back(k);
      missing("kill " + name, why);
      continue;
    }
    const CarRig::SimStatus st = rig_.sim_status();
    if (i == 3) {
      rig_.link().cut();
    } else {
      rig_.kill(static_cast<Proc>(i == 0   ? Proc::control
                                  : i == 1 ? Proc::watchdog
                                           : Proc::basestation));
    }
    const Stopping s = wait_standstill(st.time_s, 20);
    k.speed_mps = st.speed_mps;
    k.stopped = s.reached;
    k.distance_m = s.distance_m;
    k.to_standstill_s = s.to_standstill_s;
    // From the speed when the process died (the 2 m margin covers the detection time).
    k.limit_m = braking_distance_m(scenario_.vehicle, st.speed_mps) + kKillMarginM;
    // Only a kill at speed is judged on its reason: at rest the car may already stand in an
    // earlier emergency, whose reason says nothing about this kill.
    if (v >= 1.0) {
      k.expected_trip = expected_trip(name).reason;
      k.trip = observed_trip(rig_, name);
    }
    // The supervisor's brake line as well (the Arduino's own brake is in the truth): a
    // heartbeat timeout takes 250 ms, so it is given 2 s.
    const bool line_braked =
        safety::test::wait_until([&] { return rig_.brake().applied(); }, 2000ms);
    k.note = std::string("supervisor brake line ") + (line_braked ? "applied" : "released");
    // What the car's brake did (truth.csv, 10 ms rows): a dead process leaves its line as it
    // was, and the fail-safe hardware brakes on its own.
    // truth.csv is buffered by fsae-sim: wait for the rows up to now.
    const double now_s = rig_.sim_status().time_s;
    for (int w = 0; w < 300 && (rig_.all_truth().empty() || rig_.all_truth().back().time_s < now_s);
         ++w) {
      std::this_thread::sleep_for(10ms);
      rig_.poll_truth();
    }
    k.note += "; brake (truth) ";
    bool braked = false;
    for (const TruthSample& t : rig_.all_truth()) {
      if (t.time_s < st.time_s || !t.brake_applied) continue;
      char buf[64];
      std::snprintf(buf, sizeof buf, "applied after %.0f ms", (t.time_s - st.time_s) * 1e3);
      k.note += buf;
      braked = true;
      break;
    }
    if (!braked) k.note += "never applied";
    if (v < 1.0) {
      k.note += "; at rest: " + why;
      missing("kill " + name + " during a lap", why);
    }
    report_.kills.push_back(k);
    if (i == 3) {
      rig_.link().restore();
    } else {
      rig_.restart(i == 0 ? Proc::control : i == 1 ? Proc::watchdog : Proc::basestation);
    }
    // A new fsae-control has no map: give it the recorded one again.
    if (i == 0 && map_loaded_) {
      std::this_thread::sleep_for(1s);
      map_loaded_ =
          control_ok({"load-map", map_file_}, "reload the map after restarting fsae-control");
    }
  }
}

}  // namespace fsae::mission
