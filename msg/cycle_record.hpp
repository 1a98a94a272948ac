#pragma once
// The run directory's fixed records (car/run writes them, fsae-replay reads them):
//   cycles.bin  one CycleRecord per loop cycle: what the step consumed and saw, and what it
//               produced, so a replay can feed the same inputs and compare the outputs;
//   events.bin  one RunEvent per operator command consumed, ring drop and map offer taken.
// Each file starts with a RunFileHeader naming its magic, version and record size, so a file
// of another layout is refused with both versions named, never misread.

#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "msg/actuator_command.hpp"
#include "msg/operator_command.hpp"
#include "msg/safety_records.hpp"
#include "msg/vehicle_state.hpp"

namespace fsae::msg {

struct RunFileHeader {
  char magic[8];          // "FSAECYCL" (cycles.bin) or "FSAEEVNT" (events.bin)
  std::uint32_t version;  // the record's kVersion
  std::uint32_t record_bytes;
};
static_assert(sizeof(RunFileHeader) == 16);
inline constexpr char kCyclesMagic[8] = {'F', 'S', 'A', 'E', 'C', 'Y', 'C', 'L'};
inline constexpr char kEventsMagic[8] = {'F', 'S', 'A', 'E', 'E', 'V', 'N', 'T'};

// The loop's rings, in the order the records count them.
enum class RunStream : std::uint8_t {
  gps = 0,
  imu = 1,
  scans = 2,
  objects = 3,
  lowlevel_status = 4,
  lowlevel_errors = 5,
  commands = 6,
};
inline constexpr std::size_t kRunStreamCount = 7;

// 376 bytes: at the default 100 Hz, 37.6 kB/s or 2.3 MB per minute of cycles.bin.
// Version 2 added cross_track_m and heading_error_rad (the Runs page plots them; issue 14) and
// WatchdogStatus v5 (link_rtt_ns).
struct CycleRecord {
  static constexpr std::uint32_t kVersion = 2;
  std::uint32_t version;
  std::uint32_t reserved;
  std::uint64_t cycle;
  std::int64_t release_ns;                  // the step's now
  std::int64_t wake_ns;                     // when the loop thread woke
  std::int64_t compute_ns;                  // wake -> command pushed
  std::uint16_t consumed[kRunStreamCount];  // messages drained per RunStream this cycle
  std::uint8_t safety_have;
  std::uint8_t links[kDeviceCount];  // DeviceHealth per Device, as the readers reported
  std::uint8_t offer_seen;           // car::OfferSeen (car/cycle/control_cycle.hpp)
  std::uint8_t recording_held_seen;  // the saver still held the last recording
  std::uint8_t car_mode;             // CarMode after the step
  std::uint8_t control_mode;         // control::ControlMode after the step
  std::uint8_t reserved2;
  std::uint32_t offer_generation;  // of a ready or rejected offer, else 0
  std::uint32_t emergency_code;
  WatchdogStatus safety_status;
  ActuatorCommand command;  // issued_ns is stamped after the step: not compared
  double east_m, north_m, heading_rad, speed_mps;  // the estimate the step published
  // car::CycleOutputs' route terms: NaN while the car follows no route (idle, record, holding).
  double cross_track_m;      // the car from its route's curve, + left
  double heading_error_rad;  // bearing to follow minus heading, + = the route lies to the right
};
static_assert(std::is_trivially_copyable_v<CycleRecord>);
static_assert(sizeof(CycleRecord) == 376, "run file layout: bump kVersion on change");

enum class RunEventKind : std::uint32_t {
  command = 1,    // an operator command the cycle consumed (in `command`)
  ring_drop = 2,  // a reader's message the ring refused: `stream`, its per-ring `index`
  map_offer = 3,  // the cycle took a map offer: `generation`, offer_seen in `detail`
};

struct RunEvent {
  static constexpr std::uint32_t kVersion = 1;
  std::uint32_t kind;    // RunEventKind
  std::uint32_t stream;  // RunStream (ring_drop)
  std::uint64_t cycle;   // the cycle that consumed it (0 for a reader's drop: not the loop's)
  std::uint64_t index;   // ring_drop: the message's index among that ring's push attempts
  std::uint32_t generation;
  std::uint32_t detail;
  OperatorCommand command;
};
static_assert(std::is_trivially_copyable_v<RunEvent>);
static_assert(sizeof(RunEvent) == 80, "run file layout: bump kVersion on change");

}  // namespace fsae::msg
