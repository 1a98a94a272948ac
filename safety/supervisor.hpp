#pragma once
// The safety supervisor (design.md §5): a model of the original PIC's interlocks with the
// Formula Student driverless states, and none of the PIC's holes. Pure: every input, including
// the time, is an argument to step(); it allocates nothing and makes no system call.
//
//   Off --arm held, permitted--> Arming (timed steps, throttle interlock) --> Ready
//   Ready --fresh rising edge of GO after ready_delay, driverless--> Driving
//   any state but Off --any cause--> Emergency (latched)
//   Emergency --rising edge of reset with no cause left--> Off (then a new arming)
//
// Permission to drive is the AND of independent fresh checks (style.md §10): every step the
// causes are recomputed from the inputs; any cause outside Off trips, and in Off it refuses
// arming. The PIC's holes closed here (research/original-system.md §8.2): a reset goes to Off
// with the relay open and supervision running (not "closed relay, nothing watched"); the brake
// stays applied for the whole Emergency; human-on-board mode can be chosen only in Off and
// never allows Driving, so a mode toggle cannot switch supervision off under autonomy.

#include <cstdint>

#include "safety/safety_params.hpp"
#include "safety/trip_reason.hpp"

namespace fsae::safety {

enum class State : std::uint8_t { off = 0, arming = 1, ready = 2, driving = 3, emergency = 4 };
[[nodiscard]] const char* to_string(State state) noexcept;

// Human on board: the base heartbeat is not required and autonomy never drives (the human
// does, with the relay closed and the brake released once Ready). Driverless: the base link
// is supervised and GO leads to Driving.
enum class Mode : std::uint8_t { driverless = 0, human_on_board = 1 };
[[nodiscard]] const char* to_string(Mode mode) noexcept;

enum class ArmStep : std::uint8_t {
  idle = 0,
  debounce = 1,
  hold = 2,
  relay_settle = 3,
  confirm = 4,
  settle = 5,
  wait_release = 6,
  release_settle = 7,
};
[[nodiscard]] const char* to_string(ArmStep step) noexcept;

// How the watchdog's adapter saw the control process this cycle.
enum class ControlProcess : std::uint8_t { unknown = 0, running = 1, stopped = 2, dead = 3 };

struct BaseInputs {
  bool heartbeat_seen = false;         // a valid heartbeat has arrived since start
  std::int64_t last_heartbeat_ns = 0;  // when the newest valid heartbeat arrived (not a cycle)
  bool stop = false;                   // the newest valid base message was a STOP
  bool go = false;                     // levels carried by the newest valid heartbeat
  bool arm_enable = false;
  bool reset = false;
  Mode requested_mode = Mode::driverless;
};

struct ControlInputs {
  bool present = false;  // the heartbeat cell holds a value
  std::uint64_t counter = 0;
  ControlProcess process = ControlProcess::unknown;
  std::uint32_t emergency_code = 0;  // control's own reason; 0 = no request
};

struct PanelInputs {  // the car's own switches, logical (true = pressed / closed)
  bool arm_button = false;
  bool throttle_pedal = false;
  bool dash_estop = false;
};

// What the safety hardware did, from its sense lines (issue 13 item 5: the external watchdog
// had cut drive power while the base station still showed "driving").
struct ReadbackInputs {
  bool wired = false;         // sense lines configured; false = no read-back check
  bool drive_power = false;   // power present downstream of the trip relay
  bool brake_applied = true;  // the brake is applied
};

struct SupervisorInputs {
  std::int64_t now_ns = 0;  // CLOCK_MONOTONIC; must not go backwards
  BaseInputs base;
  ControlInputs control;
  PanelInputs panel;
  ReadbackInputs readback;
  bool self_check_ok = true;
};

struct SupervisorOutputs {
  bool relay_closed = false;  // drive power (trip relay closed)
  bool brake_applied = true;  // brake interlock asserted
  bool alarm = false;
  bool driving_allowed = false;  // control may command throttle
};

struct SupervisorState {
  State state = State::off;
  Mode mode = Mode::driverless;
  ArmStep arm_step = ArmStep::idle;
  std::int64_t state_since_ns = 0;
  std::int64_t step_since_ns = 0;
  std::int64_t ready_clear_since_ns = 0;      // Ready with the throttle pedal released since then
  TripReason trip_reason = TripReason::none;  // what latched the current/last Emergency
  CauseSet causes = 0;                        // what is wrong now
  ArmFault last_arm_fault = ArmFault::none;
  bool base_link_fresh = false;
  bool need_arm_release = true;  // arming needs a fresh press: held at power-up does not count
  bool prev_go = false;
  bool prev_reset = false;
  bool counter_seen = false;
  std::uint64_t last_counter = 0;
  std::int64_t counter_advanced_ns = 0;
  std::uint32_t control_emergency_code = 0;
  // What the last step commanded, which the read-back is compared with (the hardware follows
  // the lines written then), and since when it has disagreed.
  bool commanded_relay_closed = false;
  bool commanded_brake_applied = true;
  bool readback_disagrees = false;
  std::int64_t readback_disagrees_since_ns = 0;
  std::uint32_t trips = 0;
  std::uint32_t arm_aborts = 0;
  std::uint32_t rejected_go = 0;
  std::uint32_t rejected_reset = 0;
};

class Supervisor {
 public:
  explicit Supervisor(const SupervisorConfig& config) noexcept : config_(config) {}

  SupervisorOutputs step(const SupervisorInputs& in) noexcept;

  [[nodiscard]] const SupervisorState& state() const noexcept { return s_; }
  [[nodiscard]] const SupervisorConfig& config() const noexcept { return config_; }

 private:
  CauseSet persistent_causes(const SupervisorInputs& in) noexcept;
  void step_off(const SupervisorInputs& in, CauseSet causes) noexcept;
  void step_arming(const SupervisorInputs& in, CauseSet causes) noexcept;
  void step_ready(const SupervisorInputs& in, CauseSet causes) noexcept;
  void step_driving(const SupervisorInputs& in, CauseSet causes) noexcept;
  void step_emergency(const SupervisorInputs& in, CauseSet causes) noexcept;
  void enter(State next, std::int64_t now_ns) noexcept;
  void trip(TripReason reason, std::int64_t now_ns) noexcept;
  void abort_arming(ArmFault fault, std::int64_t now_ns) noexcept;
  void next_step(ArmStep step, std::int64_t now_ns) noexcept;
  [[nodiscard]] bool step_done(std::int64_t now_ns, std::int64_t duration_ns) const noexcept;
  [[nodiscard]] SupervisorOutputs outputs(std::int64_t now_ns) const noexcept;

  SupervisorConfig config_;
  SupervisorState s_;
};

}  // namespace fsae::safety
