#pragma once
// Decoded IBEO Lux messages (protocols.md §1.4, §1.6, §1.7). Trivially copyable, SI units in the
// field names, fixed-capacity arrays: they travel in SpscRings and are filled without the heap.

#include <array>
#include <cstddef>
#include <cstdint>
#include <type_traits>

namespace fsae::drivers::ibeo {

// A 12.5 Hz scan at 0.125° interleaved resolution over 110° with 4 layers and several echoes is a
// few thousand points (protocols.md §1.8 estimates 1,000–2,000 first echoes); 8192 leaves room
// for multi-echo scans. More points are counted in points_dropped, never buffered.
inline constexpr std::size_t kScanPointCapacity = 8192;
// The SDK rejects an object with more than 34 contour points (protocols.md §1.6).
inline constexpr std::size_t kMaxContourPoints = 34;
// No source gives the Lux's object limit; 128 tracked objects is far beyond an FSAE track scene.
// Further objects are validated, then counted in objects_dropped.
inline constexpr std::size_t kObjectCapacity = 128;

struct IbeoHeader {
  std::uint64_t stream_offset = 0;  // offset of the magic word in the parser's byte stream
  std::uint32_t previous_size_bytes = 0;
  std::uint32_t payload_size_bytes = 0;
  std::uint8_t device_id = 0;
  std::uint16_t data_type = 0;
  std::int64_t sent_time_unix_ns = 0;  // header NTP64 (big-endian seconds, then fraction)
};

// Scanner status bits, scan header offset 2 (protocols.md §1.4).
namespace scanner_status {
inline constexpr std::uint16_t kMotorOn = 0x0001;
inline constexpr std::uint16_t kLaserOn = 0x0002;
inline constexpr std::uint16_t kInternalFeedback = 0x0004;
inline constexpr std::uint16_t kFrequencyReached = 0x0008;
inline constexpr std::uint16_t kExternalSyncDetected = 0x0010;
inline constexpr std::uint16_t kSyncOk = 0x0020;
inline constexpr std::uint16_t kSyncMaster = 0x0040;
inline constexpr std::uint16_t kUpsideDown = 0x8000;
}  // namespace scanner_status

// Scan flags, scan header offset 42.
namespace scan_flags {
inline constexpr std::uint16_t kGroundLabelled = 0x0001;
inline constexpr std::uint16_t kDirtLabelled = 0x0002;
inline constexpr std::uint16_t kRainLabelled = 0x0004;
inline constexpr std::uint16_t kRearMirrorSide = 0x0400;
}  // namespace scan_flags

// Scan point flags, point offset 1.
namespace point_flags {
inline constexpr std::uint8_t kTransparent = 0x01;
inline constexpr std::uint8_t kClutter = 0x02;
inline constexpr std::uint8_t kGround = 0x04;
inline constexpr std::uint8_t kDirt = 0x08;
}  // namespace point_flags

struct IbeoScanPoint {
  float angle_rad = 0;  // horizontal, (−π, π], positive to the left (x forward, y left)
  float range_m = 0;
  float echo_pulse_width_m = 0;  // sent in cm; a proxy for return energy
  std::uint16_t segment_id = 0;  // "reserved" in the Lux manual, segment/object id in the SDK
  std::uint8_t layer = 0;        // low nibble of point byte 0: 0 = lowest beam (SICK)
  std::uint8_t echo = 0;         // high nibble of point byte 0: 0 = first echo
  std::uint8_t flags = 0;        // point_flags
};

struct IbeoScan {
  IbeoHeader header;
  std::int64_t rx_time_ns = 0;  // set by the reader thread
  std::uint16_t scan_number = 0;
  std::uint16_t scanner_status = 0;  // scanner_status bits
  std::uint16_t scan_flags = 0;      // scan_flags bits
  std::uint16_t ticks_per_rotation = 0;
  double sync_phase_offset_ns = 0;  // sent in units of 409.6 ns
  std::int64_t start_time_unix_ns = 0;
  std::int64_t end_time_unix_ns = 0;
  float start_angle_rad = 0;
  float end_angle_rad = 0;
  // Mounting pose as configured in the sensor, sent in angle ticks and cm.
  float mount_yaw_rad = 0;
  float mount_pitch_rad = 0;
  float mount_roll_rad = 0;
  float mount_x_m = 0;
  float mount_y_m = 0;
  float mount_z_m = 0;
  std::uint32_t point_count = 0;     // points stored below
  std::uint32_t points_dropped = 0;  // points on the wire beyond kScanPointCapacity
  std::array<IbeoScanPoint, kScanPointCapacity> points{};
  [[nodiscard]] bool truncated() const noexcept { return points_dropped != 0; }
};

struct IbeoContourPoint {
  float x_m = 0;
  float y_m = 0;
};

enum class IbeoObjectClass : std::uint16_t {
  unclassified = 0,
  unknown_small = 1,
  unknown_big = 2,
  pedestrian = 3,
  bike = 4,
  car = 5,
  truck = 6,
};

struct IbeoObject {
  std::uint16_t id = 0;
  std::uint16_t age_scans = 0;
  std::uint16_t prediction_age_scans = 0;
  std::uint16_t relative_time_ms = 0;  // after the list's scan start
  std::uint16_t classification = 0;    // IbeoObjectClass values; others are kept raw
  std::uint16_t classification_age_scans = 0;
  std::uint16_t classification_certainty_pct = 0;
  std::uint16_t contour_count = 0;  // 0xFFFF on the wire means 1, stored as 1
  float reference_x_m = 0;
  float reference_y_m = 0;
  float reference_sigma_x_m = 0;
  float reference_sigma_y_m = 0;
  float closest_x_m = 0;
  float closest_y_m = 0;
  float bbox_center_x_m = 0;
  float bbox_center_y_m = 0;
  float bbox_width_m = 0;   // y extent
  float bbox_length_m = 0;  // x extent
  float box_center_x_m = 0;
  float box_center_y_m = 0;
  float box_length_m = 0;
  float box_width_m = 0;
  float box_orientation_rad = 0;  // sent in 1/100° (SDK, ibeo_core; libsick disagrees, §1.6)
  bool absolute_velocity_invalid = false;  // x or y was −32768 (no ego-motion input)
  float absolute_velocity_x_mps = 0;
  float absolute_velocity_y_mps = 0;
  float absolute_velocity_sigma_x_mps = 0;
  float absolute_velocity_sigma_y_mps = 0;
  float relative_velocity_x_mps = 0;
  float relative_velocity_y_mps = 0;
  std::array<IbeoContourPoint, kMaxContourPoints> contour{};
};

struct IbeoObjectList {
  IbeoHeader header;
  std::int64_t rx_time_ns = 0;
  std::int64_t scan_start_time_unix_ns = 0;
  std::uint32_t object_count = 0;
  std::uint32_t objects_dropped = 0;  // objects on the wire beyond kObjectCapacity
  std::array<IbeoObject, kObjectCapacity> objects{};
};

// Errors and warnings 0x2030 (protocols.md §1.7). Every flag reads false when healthy.
struct IbeoErrorWarning {
  IbeoHeader header;
  std::int64_t rx_time_ns = 0;
  std::uint16_t error_register_1 = 0;
  std::uint16_t error_register_2 = 0;
  std::uint16_t warning_register_1 = 0;
  std::uint16_t warning_register_2 = 0;
  // errReg1
  bool scan_buffer_incomplete = false;  // 0x0004
  bool scan_buffer_overflow = false;    // 0x0008
  bool apd_under_temperature = false;   // 0x0100
  bool apd_over_temperature = false;    // 0x0200
  bool sensor_defect = false;           // 0x0100 and 0x0200 together
  bool motor_fault = false;             // 0x0002 or any of 0x0400–0x2000
  // errReg2
  bool no_scan_data = false;             // 0x0001
  bool config_data_bad = false;          // 0x0010
  bool parameters_bad = false;           // 0x0020
  bool processing_timeout = false;       // 0x0040
  bool flexres_parameter_error = false;  // 0x0200
  // warnReg1
  bool internal_comms_warning = false;  // 0x0001
  bool low_temperature = false;         // 0x0008
  bool high_temperature = false;        // 0x0010
  bool sync_problem = false;            // 0x0080
  // warnReg2
  bool can_blocked = false;            // 0x0001
  bool ethernet_blocked = false;       // 0x0002
  bool bad_can_message = false;        // 0x0004
  bool check_ethernet_data = false;    // 0x0010
  bool bad_command = false;            // 0x0020
  bool memory_access_failure = false;  // 0x0040
  [[nodiscard]] bool any_error() const noexcept {
    return (error_register_1 | error_register_2) != 0;
  }
};

// Command IDs (protocols.md §1.7).
namespace command_id {
inline constexpr std::uint16_t kReset = 0x0000;
inline constexpr std::uint16_t kGetStatus = 0x0001;
inline constexpr std::uint16_t kSaveConfig = 0x0004;
inline constexpr std::uint16_t kSetParameter = 0x0010;
inline constexpr std::uint16_t kGetParameter = 0x0011;
inline constexpr std::uint16_t kResetDefaultParameters = 0x001A;
inline constexpr std::uint16_t kStartMeasure = 0x0020;
inline constexpr std::uint16_t kStopMeasure = 0x0021;
inline constexpr std::uint16_t kErrorBit = 0x8000;  // set in a reply's echoed ID on failure
}  // namespace command_id

// Reply 0x2020 to a command.
struct IbeoCommandReply {
  IbeoHeader header;
  std::int64_t rx_time_ns = 0;
  std::uint16_t command_id = 0;  // echoed, error bit removed
  bool failed = false;           // bit 15 of the echoed ID
  // GetParameter (8-byte reply): the parameter and its raw value.
  bool has_parameter = false;
  std::uint16_t parameter_index = 0;
  std::uint32_t parameter_value = 0;
  // GetStatus (32-byte reply).
  bool has_status = false;
  std::uint16_t firmware_version = 0;
  std::uint16_t fpga_version = 0;
  std::uint16_t scanner_status = 0;
  float temperature_degc = 0;  // −(raw − 579.2364) / 3.63 (protocols.md §1.7)
};

static_assert(std::is_trivially_copyable_v<IbeoScan>);
static_assert(std::is_trivially_copyable_v<IbeoObjectList>);
static_assert(std::is_trivially_copyable_v<IbeoErrorWarning>);
static_assert(std::is_trivially_copyable_v<IbeoCommandReply>);

}  // namespace fsae::drivers::ibeo
