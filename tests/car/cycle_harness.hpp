#pragma once
// A scripted car for ControlCycle's unit tests: a level IMU at 100 Hz and an RTK GPS at 5 Hz
// at a position the test sets (the run's frame is the datum below), a watchdog status the test
// sets, and operator commands, stepped at 10 ms. No simulator: the timeline is exact.

#include <cstdint>
#include <vector>

#include "car/cycle/control_cycle.hpp"
#include "rt/alloc_guard.hpp"

namespace fsae::car::test {

inline constexpr estimation::Geodetic kDatum{-31.98, 115.81, 20.0};

struct ScriptedCar {
  explicit ScriptedCar(CycleConfig c = config());
  [[nodiscard]] static CycleConfig config();

  // The car's true position in the run's ENU frame (the GPS reports it) and heading.
  double east_m = 0, north_m = 0, heading_deg = 0;
  double speed_mps = 0;  // the position moves along the heading at this speed each step
  // The watchdog: state Driving and fresh unless told otherwise.
  bool have_status = true;
  std::uint8_t watchdog_state = 3;  // safety::State::driving
  std::int64_t status_age_ns = 0;
  // Links as the readers report them; gps and imu stream, lidar and the low level are absent.
  std::array<msg::DeviceHealth, msg::kDeviceCount> links{
      msg::DeviceHealth::streaming, msg::DeviceHealth::streaming, msg::DeviceHealth::absent,
      msg::DeviceHealth::absent};
  bool imu_sends = true, gps_sends = true;

  // One 10 ms step with these commands (seq and sent_ns filled in when 0).
  const CycleOutputs& step(std::vector<msg::OperatorCommand> commands = {});
  // Steps until the estimate is fresh (at most `max_steps`); false if it never is.
  bool settle(int max_steps = 500);

  [[nodiscard]] msg::OperatorCommand command(msg::OperatorCommandKind kind) const;
  [[nodiscard]] msg::OperatorCommand set_mode(msg::CarMode m, std::uint16_t laps = 0) const;
  [[nodiscard]] msg::OperatorCommand manual(float steering, float throttle, float brake) const;

  // A straight route north along east = 0 from north 0 to 200 m, datum kDatum.
  [[nodiscard]] static msg::Map straight_map();

  std::int64_t now_ns = 0;
  std::uint32_t seq = 0;
  ControlCycle cycle;
  CycleOutputs out{};
  std::vector<msg::OperatorCommand> sent;  // every command stepped, in order (for replays)
  rt::HeapCalls heap_in_step{};            // summed over every cycle.step() call alone

 private:
  double last_speed_mps_ = 0;
};

}  // namespace fsae::car::test
