#pragma once
// Byte-level facts of the IBEO Lux protocol (protocols.md §1): the magic word, data type IDs,
// the two NTP64 layouts (the byte-order readers are drivers/byte_order.hpp). Everything here is
// constexpr and allocation-free.

#include <cstddef>
#include <cstdint>

#include "drivers/byte_order.hpp"

namespace fsae::drivers::ibeo {

inline constexpr std::uint32_t kMagicWord = 0xAFFEC0C2U;  // on the wire: AF FE C0 C2
inline constexpr std::size_t kHeaderBytes = 24;           // protocols.md §1.2

// Data type IDs, header offset 14 (protocols.md §1.3). Lux payloads are all little-endian.
namespace data_type {
inline constexpr std::uint16_t kCommand = 0x2010;
inline constexpr std::uint16_t kCommandReply = 0x2020;
inline constexpr std::uint16_t kErrorWarning = 0x2030;
inline constexpr std::uint16_t kScan = 0x2202;
inline constexpr std::uint16_t kObjects = 0x2221;
}  // namespace data_type

// Seconds from 1900-01-01 (NTP epoch) to 1970-01-01 (Unix epoch): 70 years with 17 leap days.
inline constexpr std::int64_t kNtpToUnixSeconds = 2208988800LL;

// The header's NTP64 is big-endian seconds then fraction; a payload's NTP64 is one little-endian
// 64-bit integer, so the fraction comes first on the wire (protocols.md §4.2). Both end up here:
// seconds in the high 32 bits, fraction (units of 2^-32 s) in the low 32 bits.
// Era 0 only (until 2036-02-07); the fraction is truncated to whole nanoseconds.
[[nodiscard]] constexpr std::int64_t ntp64_to_unix_ns(std::uint64_t ntp) noexcept {
  const auto seconds = static_cast<std::int64_t>(ntp >> 32);
  const std::uint64_t fraction = ntp & 0xFFFFFFFFULL;
  // fraction < 2^32 and 1e9 < 2^30, so the product fits in 62 bits.
  const auto frac_ns = static_cast<std::int64_t>((fraction * 1000000000ULL) >> 32);
  return (seconds - kNtpToUnixSeconds) * 1000000000LL + frac_ns;
}

// The inverse, rounding the fraction up so that ntp64_to_unix_ns(unix_ns_to_ntp64(t)) == t
// (a nanosecond is 4.29 fraction units, so the ceiling still truncates back to t).
[[nodiscard]] constexpr std::uint64_t unix_ns_to_ntp64(std::int64_t unix_ns) noexcept {
  std::int64_t seconds = unix_ns / 1000000000LL;
  std::int64_t rem_ns = unix_ns % 1000000000LL;
  if (rem_ns < 0) {
    rem_ns += 1000000000LL;
    seconds -= 1;
  }
  const std::uint64_t fraction =
      ((static_cast<std::uint64_t>(rem_ns) << 32) + 999999999ULL) / 1000000000ULL;
  return (static_cast<std::uint64_t>(seconds + kNtpToUnixSeconds) << 32) + fraction;
}

}  // namespace fsae::drivers::ibeo
