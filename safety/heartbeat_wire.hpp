#pragma once
// The heartbeat link's datagram (design.md §4): one fixed-size, little-endian layout for the
// three messages, authenticated with libsodium crypto_auth (HMAC-SHA-512-256) under a 32-byte
// pre-shared key. Pure: bytes in, bytes out.
//
//  off size field
//    0    4 magic "FSHB"            40    8 peer_session (the other side's session, echoed)
//    4    1 version (2)             48    8 echo_sequence (status: base datagram answered)
//    5    1 type                    56    8 echo_send_time_ns (its send time, base clock)
//    6    2 flags                   64    4 state, trip_reason, arm_step, mode (status)
//    8    4 car_id                  68    4 causes (status)
//   12    4 reserved (0)            72    2 link_quality_permille (status)
//                                   74    1 read-back bits (status), 1 reserved (0)
//   16    8 session_id (per boot, never 0)  76    4 control_emergency_code (status)
//   24    8 sequence (strictly up)  80    8 dropped datagrams (status)
//   32    8 send_time_ns (sender's CLOCK_MONOTONIC)
//
// Bytes 80..87 are `dropped` in a status and `base_rtt_ns` in a heartbeat or STOP: the base
// station's newest round-trip time (0 = not measured yet), so the car can show it too. A
// version-2 base that sent 0 there is read as "not measured"; a negative time is malformed.
//   88   32 MAC over bytes 0..87
//
// The MAC is checked before any field is trusted; every message kind is the same size, so a
// truncated or oversized datagram is refused on its length alone.

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

namespace fsae::safety {

inline constexpr std::size_t kBodyBytes = 88;
inline constexpr std::size_t kMacBytes = 32;
inline constexpr std::size_t kDatagramBytes = kBodyBytes + kMacBytes;
inline constexpr std::size_t kKeyBytes = 32;
inline constexpr std::uint32_t kMagic = 0x42485346;  // "FSHB" little-endian
// 2: byte 74 carries the hardware read-back (was reserved, so a version-1 peer refuses it).
inline constexpr std::uint8_t kWireVersion = 2;

struct LinkKey {
  std::array<std::uint8_t, kKeyBytes> bytes{};
};

enum class MessageType : std::uint8_t { heartbeat = 1, stop = 2, status = 3 };

namespace flags {
inline constexpr std::uint16_t go = 1U << 0;
inline constexpr std::uint16_t arm_enable = 1U << 1;
inline constexpr std::uint16_t reset = 1U << 2;
inline constexpr std::uint16_t human_on_board = 1U << 3;
inline constexpr std::uint16_t all = go | arm_enable | reset | human_on_board;
}  // namespace flags

struct StatusBody {
  std::uint8_t state = 0;
  std::uint8_t trip_reason = 0;
  std::uint8_t arm_step = 0;
  std::uint8_t mode = 0;
  std::uint32_t causes = 0;
  std::uint16_t link_quality_permille = 0;
  std::uint32_t control_emergency_code = 0;
  std::uint64_t dropped = 0;
  // The safety hardware's read-back (safety::ReadbackInputs), byte 74 bits 0..2.
  bool readback_wired = false;
  bool drive_power_sense = false;
  bool brake_sense = false;
};

struct Datagram {
  MessageType type = MessageType::heartbeat;
  std::uint16_t flags = 0;
  std::uint32_t car_id = 0;
  std::uint64_t session_id = 0;
  std::uint64_t sequence = 0;
  std::int64_t send_time_ns = 0;
  std::uint64_t peer_session = 0;
  std::uint64_t echo_sequence = 0;
  std::int64_t echo_send_time_ns = 0;
  std::int64_t base_rtt_ns = 0;  // heartbeat and STOP only (bytes 80..87)
  StatusBody status;
};

enum class DecodeResult : std::uint8_t {
  ok = 0,
  truncated = 1,  // shorter than kDatagramBytes
  oversized = 2,  // longer than kDatagramBytes
  bad_mac = 3,
  malformed = 4,  // authentic but wrong magic, version, type, flags, reserved bytes, session 0
};
[[nodiscard]] const char* to_string(DecodeResult result) noexcept;

// Calls sodium_init() once (thread-safe, idempotent). Start-up only: it may read the kernel's
// random source. Returns false if libsodium cannot initialise.
[[nodiscard]] bool crypto_init() noexcept;

// Writes the datagram and its MAC into out. Allocation-free.
void encode(const Datagram& d, const LinkKey& key,
            std::span<std::uint8_t, kDatagramBytes> out) noexcept;

// Verifies length and MAC, then parses. `out` is written only when the result is ok.
[[nodiscard]] DecodeResult decode(std::span<const std::uint8_t> bytes, const LinkKey& key,
                                  Datagram& out) noexcept;

}  // namespace fsae::safety
