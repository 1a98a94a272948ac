#pragma once
// The loop's command to the low-level writer thread (an SpscRing inside fsae-control), in the
// Arduino's raw units, with the stamps that let a run account for its latency: the loop release
// that computed it and the first-byte read times of the newest IMU sample and GPS fix it used.

#include <cstdint>
#include <type_traits>

namespace fsae::msg {

struct ActuatorCommand {
  static constexpr std::uint32_t kVersion = 1;
  std::uint32_t version;
  std::uint32_t reserved;
  std::uint64_t cycle;        // the loop cycle that computed it
  std::int64_t release_ns;    // CLOCK_MONOTONIC release of that cycle
  std::int64_t issued_ns;     // when the loop pushed it (the writer's staleness runs from here)
  std::int64_t imu_read_ns;   // first byte of the newest IMU sample in the estimate; 0 = none
  std::int64_t gps_read_ns;   // first byte of the newest GPS fix in the estimate; 0 = none
  std::int16_t steer_cmd;     // -128 (full left) .. 127 (full right), firmware units
  std::uint8_t throttle_cmd;  // 0..255
  std::uint8_t brake_cmd;     // 0..255; never both throttle and brake
  std::uint32_t reserved2;
};
static_assert(std::is_trivially_copyable_v<ActuatorCommand>);
static_assert(sizeof(ActuatorCommand) == 56, "ring layout: bump kVersion on change");

}  // namespace fsae::msg
