#pragma once
// Decoded Xsens messages. Trivially copyable: they travel in SpscRings.

#include <array>
#include <cstdint>
#include <type_traits>

namespace fsae::drivers::xsens {

// Local frame of orientation (and free acceleration). Legacy units default to NWU (X magnetic
// north, Y west, Z up) with NED optional; mk4+ units default to ENU (protocols.md §2.5).
enum class CoordinateFrame : std::uint8_t { enu, ned, nwu, unknown };

// MTData2 data-ID bits 1:0; legacy OutputSettings bits 9:8 (float64 is MTData2 only).
enum class Precision : std::uint8_t { float32 = 0, fixed12_20 = 1, fixed16_32 = 2, float64 = 3 };

enum class DataSource : std::uint8_t { legacy_mtdata, mtdata2 };

struct XsensPresent {
  bool temperature = false;
  bool accel = false;
  bool free_accel = false;
  bool gyro = false;
  bool mag = false;
  bool quaternion = false;
  bool rotation = false;
  bool euler = false;
  bool status_byte = false;
  bool status_word = false;
  bool sample_counter = false;
  bool packet_counter = false;
  bool sample_time_fine = false;
};

// One MTData (0x32) or MTData2 (0x36) sample. Fields not flagged in `present` are zero.
struct XsensData {
  std::int64_t rx_time_ns = 0;  // set by the reader thread
  std::uint64_t stream_offset = 0;
  DataSource source = DataSource::mtdata2;
  CoordinateFrame frame = CoordinateFrame::unknown;  // of orientation and free_accel
  XsensPresent present;
  double temperature_degc = 0;
  std::array<double, 3> accel_mps2{};       // sensor frame S
  std::array<double, 3> free_accel_mps2{};  // local frame L, gravity removed
  std::array<double, 3> gyro_radps{};       // sensor frame S
  std::array<double, 3> mag_au{};           // sensor frame, normalised to Earth's field
  std::array<double, 4> quaternion_LS{};    // q0 (real), q1, q2, q3: rotates S to L
  // R_LS row-major in memory: v_L[r] = sum_c R_LS[3 r + c] v_S[c]. The wire is column-major.
  std::array<double, 9> R_LS{};
  std::array<double, 3> euler_deg{};  // roll, pitch, yaw (Z-Y'-X'')
  std::uint32_t status_word = 0;
  std::uint8_t status_byte = 0;
  std::uint16_t sample_counter = 0;    // legacy, wraps
  std::uint16_t packet_counter = 0;    // MTData2, wraps
  std::uint32_t sample_time_fine = 0;  // MTData2, 10 kHz ticks
  std::uint16_t unknown_packets = 0;   // MTData2 packets skipped by their size byte
};
static_assert(std::is_trivially_copyable_v<XsensData>);

// A non-data message (an Ack, DeviceID, Error, WakeUp, ...), payload copied up to capacity.
inline constexpr std::size_t kReplyPayloadCapacity = 256;
struct XsensReply {
  std::int64_t rx_time_ns = 0;
  std::uint64_t stream_offset = 0;
  std::uint8_t mid = 0;
  std::uint16_t payload_size = 0;  // as on the wire; payload holds min(size, capacity) bytes
  std::array<std::uint8_t, kReplyPayloadCapacity> payload{};
  [[nodiscard]] bool truncated() const noexcept { return payload_size > payload.size(); }
};
static_assert(std::is_trivially_copyable_v<XsensReply>);

// Which legacy MTData layout the device was told to send (SetOutputMode / SetOutputSettings).
// The defaults are the original car's: CALIB|ORIENT, sample counter + matrix + acc/gyr + NED
// (draget/SAEAuto Control/Xsens.cpp; protocols.md §2.3): 62-byte payload, 67-byte frame.
struct LegacyOutputConfig {
  std::uint16_t output_mode = 0x0006;
  std::uint32_t output_settings = 0x80000049;
};

// Legacy OutputMode bits (protocols.md §2.3).
namespace legacy_mode {
inline constexpr std::uint16_t kTemperature = 0x0001;
inline constexpr std::uint16_t kCalibrated = 0x0002;
inline constexpr std::uint16_t kOrientation = 0x0004;
inline constexpr std::uint16_t kAuxiliary = 0x0008;
inline constexpr std::uint16_t kPosition = 0x0010;
inline constexpr std::uint16_t kVelocity = 0x0020;
inline constexpr std::uint16_t kStatus = 0x0800;
inline constexpr std::uint16_t kRaw = 0x4000;
}  // namespace legacy_mode

// Legacy OutputSettings bits (protocols.md §2.3).
namespace legacy_settings {
inline constexpr std::uint32_t kTimestampMask = 0x3;
inline constexpr std::uint32_t kSampleCounter = 0x1;
inline constexpr std::uint32_t kUtc = 0x2;
inline constexpr std::uint32_t kOrientationMask = 0xC;
inline constexpr std::uint32_t kQuaternion = 0x0;
inline constexpr std::uint32_t kEuler = 0x4;
inline constexpr std::uint32_t kMatrix = 0x8;
inline constexpr std::uint32_t kNoAcc = 0x10;
inline constexpr std::uint32_t kNoGyr = 0x20;
inline constexpr std::uint32_t kNoMag = 0x40;
inline constexpr std::uint32_t kFormatMask = 0x300;
inline constexpr std::uint32_t kNoAin1 = 0x400;
inline constexpr std::uint32_t kNoAin2 = 0x800;
inline constexpr std::uint32_t kNed = 0x80000000;
}  // namespace legacy_settings

// MTData2 data IDs (group | type; protocols.md §2.4). Low nibble: frame bits 3:2, precision 1:0.
namespace data_id {
inline constexpr std::uint16_t kTemperature = 0x0810;
inline constexpr std::uint16_t kPacketCounter = 0x1020;
inline constexpr std::uint16_t kSampleTimeFine = 0x1060;
inline constexpr std::uint16_t kQuaternion = 0x2010;
inline constexpr std::uint16_t kRotationMatrix = 0x2020;
inline constexpr std::uint16_t kEulerAngles = 0x2030;
inline constexpr std::uint16_t kAcceleration = 0x4020;
inline constexpr std::uint16_t kFreeAcceleration = 0x4030;
inline constexpr std::uint16_t kRateOfTurn = 0x8020;
inline constexpr std::uint16_t kMagneticField = 0xC020;
inline constexpr std::uint16_t kStatusByte = 0xE010;
inline constexpr std::uint16_t kStatusWord = 0xE020;
inline constexpr std::uint16_t kTypeMask = 0xFFF0;
inline constexpr std::uint16_t kFrameMask = 0x000C;
inline constexpr std::uint16_t kPrecisionMask = 0x0003;
inline constexpr std::uint16_t kEnu = 0x0;
inline constexpr std::uint16_t kNed = 0x4;
inline constexpr std::uint16_t kNwu = 0x8;
}  // namespace data_id

[[nodiscard]] const char* to_string(CoordinateFrame frame) noexcept;
[[nodiscard]] const char* to_string(Precision precision) noexcept;

}  // namespace fsae::drivers::xsens
