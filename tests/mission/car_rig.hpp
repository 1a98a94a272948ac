#pragma once
// The car as a mission runs it: fsae-sim, fsae-watchdog, fsae-control and fsae-basestation as
// separate processes on one RunSettings, the low-level cable in between (LowLevelLink), the
// brake line watched at 50 us, the truth read as it grows, and the supervisor's arming sequence
// driven the way an operator drives it (the arm button through `fsae-sim ctl`, GO, STOP, clear
// and reset typed into the base station's key pipe). Test side: blocking, allocating.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ipc/shm_segment.hpp"
#include "msg/safety_records.hpp"
#include "msg/safety_segment.hpp"
#include "safety/supervisor.hpp"
#include "tests/mission/brake_watch.hpp"
#include "tests/mission/lowlevel_link.hpp"
#include "tests/mission/run_settings.hpp"
#include "tests/mission/truth_tail.hpp"
#include "tests/safety/processes.hpp"

namespace fsae::mission {

enum class Proc { sim, watchdog, control, basestation };

struct CtlResult {
  int exit_code = -1;
  std::string output;
};

class CarRig {
 public:
  // Starts every process; throws std::runtime_error naming the process that did not come up,
  // with the end of its log.
  CarRig(const Binaries& bins, const RunSettings& settings);
  ~CarRig();
  CarRig(const CarRig&) = delete;
  CarRig& operator=(const CarRig&) = delete;

  // Whole job or the loop-only stand-in; why_not says why the whole job did not start.
  [[nodiscard]] bool control_is_whole_job() const { return whole_job_; }
  [[nodiscard]] const std::string& control_refusal() const { return control_refusal_; }

  std::string sim_ctl(const std::vector<std::string>& words);
  CtlResult control_ctl(const std::vector<std::string>& words);
  [[nodiscard]] msg::WatchdogStatus status() const;
  [[nodiscard]] safety::State state() const { return static_cast<safety::State>(status().state); }
  [[nodiscard]] std::string describe() const;
  // The simulator's own view (`ctl status`): time_s, speed_mps, east_m, north_m, drive_power.
  struct SimStatus {
    double time_s = 0, speed_mps = 0, east_m = 0, north_m = 0;
    bool drive_power = false, ebrake_latched = false;  // the Arduino's own latched brake
  };
  SimStatus sim_status();

  // The supervisor's sequence from whatever state; false with why() set on failure.
  bool to_ready();
  bool to_driving();  // to_ready, the 5 s ready delay, a fresh GO
  [[nodiscard]] const std::string& why() const { return why_; }
  // Types STOP into the base station; returns the time it was written.
  std::int64_t press_stop();
  void clear_stop();

  void kill(Proc p);
  // Starts it again on the same settings (a restarted watchdog makes a new segment, which
  // fsae-control must find by itself; the loop-only stand-in is restarted with it).
  void restart(Proc p);
  LowLevelLink& link() { return *link_; }
  [[nodiscard]] const RunSettings& settings() const { return s_; }
  BrakeWatch& brake() { return *brake_; }

  // Reads the truth rows written since the last call into all_truth().
  void poll_truth();
  [[nodiscard]] const std::vector<TruthSample>& all_truth() const { return truth_; }

  [[nodiscard]] std::string log_tail(Proc p) const;
  [[nodiscard]] std::string log_path(Proc p) const;
  // Stops control with SIGTERM so it writes its report; true when it exited.
  bool stop_control_for_report();

 private:
  void start(Proc p);
  void start_control();
  void attach_safety();
  bool fail(const std::string& where);

  Binaries bins_;
  RunSettings s_;
  std::string control_devices_;
  safety::test::Child sim_, watchdog_, control_, base_;
  std::optional<ipc::ShmObject<msg::SafetyShm>> safety_;
  std::unique_ptr<LowLevelLink> link_;
  std::unique_ptr<BrakeWatch> brake_;
  TruthTail tail_;
  std::vector<TruthSample> truth_;
  bool whole_job_ = false;
  std::string control_refusal_;
  std::string why_;
};

[[nodiscard]] const char* to_string(Proc p);

}  // namespace fsae::mission
