#include "safety/heartbeat_wire.hpp"

#include <sodium.h>

#include <utility>

namespace fsae::safety {
namespace {

static_assert(crypto_auth_BYTES == kMacBytes, "crypto_auth is HMAC-SHA-512-256: 32-byte tag");
static_assert(crypto_auth_KEYBYTES == kKeyBytes);

// Little-endian field access, unrolled at compile time (one statement per byte).
template <typename T>
void put(std::uint8_t* p, T v) noexcept {
  const auto u = static_cast<std::uint64_t>(v);
  [&]<std::size_t... I>(std::index_sequence<I...>) {
    ((p[I] = static_cast<std::uint8_t>(u >> (8 * I))), ...);
  }
  (std::make_index_sequence<sizeof(T)>{});
}

template <typename T>
T get(const std::uint8_t* p) noexcept {
  std::uint64_t u = 0;
  [&]<std::size_t... I>(std::index_sequence<I...>) {
    ((u |= static_cast<std::uint64_t>(p[I]) << (8 * I)), ...);
  }
  (std::make_index_sequence<sizeof(T)>{});
  return static_cast<T>(u);
}

}  // namespace

const char* to_string(DecodeResult result) noexcept {
  switch (result) {
    case DecodeResult::ok:
      return "ok";
    case DecodeResult::truncated:
      return "truncated";
    case DecodeResult::oversized:
      return "oversized";
    case DecodeResult::bad_mac:
      return "bad_mac";
    case DecodeResult::malformed:
      return "malformed";
  }
  return "unknown";
}

bool crypto_init() noexcept {
  return sodium_init() >= 0;
}

void encode(const Datagram& d, const LinkKey& key,
            std::span<std::uint8_t, kDatagramBytes> out) noexcept {
  std::uint8_t* p = out.data();
  put<std::uint32_t>(p + 0, kMagic);
  put<std::uint8_t>(p + 4, kWireVersion);
  put<std::uint8_t>(p + 5, static_cast<std::uint8_t>(d.type));
  put<std::uint16_t>(p + 6, d.flags);
  put<std::uint32_t>(p + 8, d.car_id);
  put<std::uint32_t>(p + 12, 0U);
  put<std::uint64_t>(p + 16, d.session_id);
  put<std::uint64_t>(p + 24, d.sequence);
  put<std::int64_t>(p + 32, d.send_time_ns);
  put<std::uint64_t>(p + 40, d.peer_session);
  put<std::uint64_t>(p + 48, d.echo_sequence);
  put<std::int64_t>(p + 56, d.echo_send_time_ns);
  put<std::uint8_t>(p + 64, d.status.state);
  put<std::uint8_t>(p + 65, d.status.trip_reason);
  put<std::uint8_t>(p + 66, d.status.arm_step);
  put<std::uint8_t>(p + 67, d.status.mode);
  put<std::uint32_t>(p + 68, d.status.causes);
  put<std::uint16_t>(p + 72, d.status.link_quality_permille);
  put<std::uint8_t>(p + 74, static_cast<std::uint8_t>((d.status.readback_wired ? 1U : 0U) |
                                                      (d.status.drive_power_sense ? 2U : 0U) |
                                                      (d.status.brake_sense ? 4U : 0U)));
  put<std::uint8_t>(p + 75, 0U);
  put<std::uint32_t>(p + 76, d.status.control_emergency_code);
  put<std::uint64_t>(p + 80, d.type == MessageType::status
                                 ? d.status.dropped
                                 : static_cast<std::uint64_t>(d.base_rtt_ns));
  crypto_auth(p + kBodyBytes, p, kBodyBytes, key.bytes.data());
}

DecodeResult decode(std::span<const std::uint8_t> bytes, const LinkKey& key,
                    Datagram& out) noexcept {
  if (bytes.size() < kDatagramBytes) return DecodeResult::truncated;
  if (bytes.size() > kDatagramBytes) return DecodeResult::oversized;
  const std::uint8_t* p = bytes.data();
  if (crypto_auth_verify(p + kBodyBytes, p, kBodyBytes, key.bytes.data()) != 0) {
    return DecodeResult::bad_mac;
  }
  const auto type = get<std::uint8_t>(p + 5);
  const auto flag_bits = get<std::uint16_t>(p + 6);
  const bool known_type = type >= static_cast<std::uint8_t>(MessageType::heartbeat) &&
                          type <= static_cast<std::uint8_t>(MessageType::status);
  if (get<std::uint32_t>(p) != kMagic || get<std::uint8_t>(p + 4) != kWireVersion || !known_type ||
      (flag_bits & ~flags::all) != 0 || get<std::uint32_t>(p + 12) != 0 ||
      (get<std::uint8_t>(p + 74) & ~7U) != 0 || get<std::uint8_t>(p + 75) != 0) {
    return DecodeResult::malformed;
  }
  Datagram d;
  d.type = static_cast<MessageType>(type);
  d.flags = flag_bits;
  d.car_id = get<std::uint32_t>(p + 8);
  d.session_id = get<std::uint64_t>(p + 16);
  d.sequence = get<std::uint64_t>(p + 24);
  d.send_time_ns = get<std::int64_t>(p + 32);
  d.peer_session = get<std::uint64_t>(p + 40);
  d.echo_sequence = get<std::uint64_t>(p + 48);
  d.echo_send_time_ns = get<std::int64_t>(p + 56);
  d.status.state = get<std::uint8_t>(p + 64);
  d.status.trip_reason = get<std::uint8_t>(p + 65);
  d.status.arm_step = get<std::uint8_t>(p + 66);
  d.status.mode = get<std::uint8_t>(p + 67);
  d.status.causes = get<std::uint32_t>(p + 68);
  d.status.link_quality_permille = get<std::uint16_t>(p + 72);
  d.status.control_emergency_code = get<std::uint32_t>(p + 76);
  if (d.type == MessageType::status) {
    d.status.dropped = get<std::uint64_t>(p + 80);
  } else {
    d.base_rtt_ns = get<std::int64_t>(p + 80);
    if (d.base_rtt_ns < 0) return DecodeResult::malformed;
  }
  const auto readback = get<std::uint8_t>(p + 74);
  d.status.readback_wired = (readback & 1U) != 0;
  d.status.drive_power_sense = (readback & 2U) != 0;
  d.status.brake_sense = (readback & 4U) != 0;
  out = d;
  return DecodeResult::ok;
}

}  // namespace fsae::safety
