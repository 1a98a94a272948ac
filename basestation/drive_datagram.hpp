#pragma once
// The joystick's drive datagram, base station -> fsae-operator (issue 14, Drive): one fixed
// 80-byte little-endian layout authenticated with libsodium crypto_auth (HMAC-SHA-512-256)
// under a pre-shared 32-byte key, like the heartbeat (safety/heartbeat_wire.hpp) but with its
// own magic, so neither link ever accepts the other's datagrams even under one key.
// Pure: bytes and times in, decisions out; allocation-free.
//
//  off size field
//    0    4 magic "FSJD"                24  8 send_time_ns (sender's CLOCK_MONOTONIC)
//    4    1 version (1)                 32  4 steering, float32, -1 (left) .. 1 (right)
//    5    1 flags (bit 0: dead-man held) 36  4 throttle, float32, 0 .. 1
//    6    2 reserved (0)                40  4 brake, float32, 0 .. 1
//    8    8 session_id (per boot, != 0) 44  4 reserved (0)
//   16    8 sequence (strictly up)      48 32 MAC over bytes 0..47
//
// The MAC is checked before any field is trusted.

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "safety/heartbeat_wire.hpp"

namespace fsae::basestation {

inline constexpr std::size_t kDriveBodyBytes = 48;
inline constexpr std::size_t kDriveDatagramBytes = kDriveBodyBytes + safety::kMacBytes;
inline constexpr std::uint32_t kDriveMagic = 0x444A5346;  // "FSJD" little-endian
inline constexpr std::uint8_t kDriveWireVersion = 1;
inline constexpr std::uint8_t kDeadmanHeldFlag = 1U << 0;

struct DriveDatagram {
  std::uint64_t session_id = 0;
  std::uint64_t sequence = 0;
  std::int64_t send_time_ns = 0;
  float steering = 0;  // -1 full left .. 1 full right (msg::OperatorCommand's sense)
  float throttle = 0;  // 0..1
  float brake = 0;     // 0..1
  bool deadman_held = false;
};

using DriveBytes = std::array<std::uint8_t, kDriveDatagramBytes>;

// Writes the datagram and its MAC. The caller keeps the values in range (decode refuses
// others).
void encode_drive(const DriveDatagram& d, const safety::LinkKey& key,
                  std::span<std::uint8_t, kDriveDatagramBytes> out) noexcept;

enum class DriveResult : std::uint8_t {
  fresh = 0,            // accepted: the newest of the adopted session
  truncated = 1,        // shorter than kDriveDatagramBytes
  oversized = 2,        // longer
  bad_mac = 3,          // not made with our key (or corrupted)
  malformed = 4,        // authentic, but wrong magic, version, flags, reserved bytes or session 0
  out_of_range = 5,     // authentic, but a value is NaN or outside its range
  old_sequence = 6,     // not newer than the newest of its session: replayed or reordered
  wrong_session = 7,    // another session while the adopted one is still talking
  retired_session = 8,  // a session this receiver adopted and replaced: a replay
};
inline constexpr std::size_t kDriveResultCount = 9;
[[nodiscard]] const char* to_string(DriveResult r) noexcept;

// Length, MAC, layout and ranges; `out` is written only on `fresh`.
[[nodiscard]] DriveResult decode_drive(std::span<const std::uint8_t> bytes,
                                       const safety::LinkKey& key, DriveDatagram& out) noexcept;

// The operator's end: decodes, and keeps one base-station session. A new session is adopted
// when none is or the adopted one has been silent for `session_switch_ns`, so a second base
// station (or a replay of another boot) cannot take over a joystick that is driving; the
// sessions it replaced are remembered, so their replays are refused for this receiver's life.
class DriveReceiver {
 public:
  static constexpr std::size_t kRetiredSessions = 16;

  DriveReceiver(const safety::LinkKey& key, std::int64_t session_switch_ns) noexcept
      : key_(key), session_switch_ns_(session_switch_ns) {}

  // `out` is written only on `fresh`.
  DriveResult accept(std::span<const std::uint8_t> bytes, std::int64_t now_ns,
                     DriveDatagram& out) noexcept;

  [[nodiscard]] std::uint64_t count(DriveResult r) const noexcept {
    return counts_[static_cast<std::size_t>(r)];
  }
  [[nodiscard]] std::uint64_t session() const noexcept { return session_; }
  // Receive time of the newest fresh datagram; 0 before the first.
  [[nodiscard]] std::int64_t last_fresh_ns() const noexcept { return last_fresh_ns_; }

 private:
  DriveResult judge(std::span<const std::uint8_t> bytes, std::int64_t now_ns,
                    DriveDatagram& out) noexcept;
  [[nodiscard]] bool retired(std::uint64_t session) const noexcept;

  safety::LinkKey key_;
  std::int64_t session_switch_ns_;
  std::uint64_t session_ = 0;  // 0: none adopted (decode never lets 0 through)
  std::uint64_t last_seq_ = 0;
  std::int64_t last_fresh_ns_ = 0;
  std::array<std::uint64_t, kRetiredSessions> retired_{};
  std::size_t retired_next_ = 0;
  std::array<std::uint64_t, kDriveResultCount> counts_{};
};

// What the operator forwards as manual_drive: the stick as sent while the dead-man is held;
// brake 1, throttle 0 (steering kept) when it is not.
struct ManualDrive {
  float steering = 0;
  float throttle = 0;
  float brake = 1;
};
[[nodiscard]] ManualDrive manual_drive_of(const DriveDatagram& d) noexcept;

// The base station's end: numbers and stamps each datagram of one per-boot session.
class DriveSender {
 public:
  DriveSender(const safety::LinkKey& key, std::uint64_t session) noexcept
      : key_(key), session_(session) {}
  void make(std::int64_t now_ns, float steering, float throttle, float brake, bool deadman_held,
            std::span<std::uint8_t, kDriveDatagramBytes> out) noexcept;
  [[nodiscard]] std::uint64_t sent() const noexcept { return sequence_; }

 private:
  safety::LinkKey key_;
  std::uint64_t session_;
  std::uint64_t sequence_ = 0;
};

}  // namespace fsae::basestation
