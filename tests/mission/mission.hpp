#pragma once
// The mission's steps over one CarRig: record a lap with the simulated driver, drive it
// autonomously, STOP during a lap and at rest, kill each process (and cut the low-level
// cable) during a lap, and collect the loop's figures. Every step prints its progress; a step
// whose piece is missing (fsae-sim's driver, fsae-control's whole job or a ctl word) is
// named in Report::not_run with what refused it, and the steps after it that need it say so.

#include <cstdio>
#include <string>
#include <vector>

#include "control/map/map_types.hpp"
#include "sim/scenario/scenario.hpp"
#include "tests/mission/car_rig.hpp"
#include "tests/mission/laps.hpp"
#include "tests/mission/report.hpp"

namespace fsae::mission {

// One line of progress on stdout, flushed (the mission runs for minutes).
inline void progress(const std::string& s) {
  std::printf("mission: %s\n", s.c_str());
  std::fflush(stdout);
}

struct MissionOptions {
  int laps = 2;
  bool quick = false;
  bool functional = false;  // Report::functional
  double record_speed_mps = 6.0;
  int stop_presses = 20;  // in all, the one during a lap included
};

class Mission {
 public:
  Mission(CarRig& rig, Report& report, const MissionOptions& options,
          const sim::Scenario& scenario);

  // Records a lap (record_lap); when that fails, the centre-line map stands in.
  void record();
  void autonomous();
  void stop_during_lap();
  void stops_at_rest(int presses);
  void kills();
  void loop_figures(const std::string& cyclictest_hist, const std::string& control_report,
                    const std::string& control_hist);

 private:
  // rig.to_driving(); when fsae-control's own emergency will not clear, says so and restarts it.
  bool arm_to_driving(std::string& why);
  // Waits for fsae-control's estimate to be fresh (the whole job only).
  bool estimate_ready(std::string& why);
  // Arms into Driving and, when a map is loaded, starts an autonomous lap and waits until the
  // car is at speed. Returns the speed reached (0 at rest); why_at_rest says why not moving.
  double start_lap(std::string& why_at_rest);
  // Waits (up to limit_s) for standstill after event_time_s and the truth rows that show it.
  Stopping wait_standstill(double event_time_s, double limit_s);
  void record_lap();
  // The stand-in for a recording that could not be made (centre_line_map.hpp).
  void load_centre_line_map();
  bool control_ok(const std::vector<std::string>& words, const std::string& step);
  void missing(const std::string& step, const std::string& why);
  [[nodiscard]] double lap_limit_s() const;

  CarRig& rig_;
  Report& report_;
  MissionOptions options_;
  const sim::Scenario& scenario_;
  std::vector<control::map::EnuPoint> true_path_;
  std::string map_file_;
  bool map_loaded_ = false;
  bool centre_line_ = false;  // the map is the centre-line stand-in
  std::string why_no_map_ = "no lap was recorded";
};

}  // namespace fsae::mission
