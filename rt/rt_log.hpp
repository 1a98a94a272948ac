#pragma once
// Logging from real-time threads: the RT side copies a fixed-size record (time, level, a format
// string literal and up to six numeric arguments) into an SPSC ring and never formats, locks or
// allocates; a normal-priority thread (RtLogDrain) pops records and formats them with spdlog.
// A full ring drops the record and counts it.

#include <array>
#include <concepts>
#include <cstdint>
#include <string>
#include <type_traits>

#include "ipc/spsc_ring.hpp"
#include "rt/clock.hpp"

namespace fsae::rt {

enum class LogLevel : std::uint8_t { trace, debug, info, warn, error };

// A value the drain thread names (a state, a set of cause bits): the RT side copies the value and
// a pointer to a naming function, the drain calls it, so logs say `ready` and not `3`.
struct RtNamed {
  std::uint64_t value = 0;
  std::string (*name)(std::uint64_t) = nullptr;
};

struct RtLogArg {
  enum class Kind : std::uint8_t { none, signed_int, unsigned_int, real, named };
  Kind kind = Kind::none;
  union {
    std::int64_t i;
    std::uint64_t u;
    double d;
  } value{};
  std::string (*name)(std::uint64_t) = nullptr;  // named only
};

inline constexpr std::size_t kRtLogMaxArgs = 6;

struct RtLogRecord {
  std::int64_t time_ns = 0;
  // Must point at storage that outlives the drain thread: a string literal. fmt syntax ("{}").
  const char* format = nullptr;
  LogLevel level = LogLevel::info;
  std::uint8_t arg_count = 0;
  std::array<RtLogArg, kRtLogMaxArgs> args{};
};
static_assert(std::is_trivially_copyable_v<RtLogRecord>);

template <class T>
concept RtLoggable = std::is_arithmetic_v<T> || std::is_enum_v<T> || std::same_as<T, RtNamed>;

class RtLog {
 public:
  static constexpr std::size_t kCapacity = 1024;

  // RT-safe: copies the record into the ring. False (and counted) when the ring is full.
  template <RtLoggable... Args>
  [[nodiscard]] bool try_log(LogLevel level, const char* format_literal, Args... args) noexcept {
    static_assert(sizeof...(Args) <= kRtLogMaxArgs, "at most six arguments per RT log record");
    RtLogRecord record;
    record.time_ns = monotonic_now_ns();
    record.format = format_literal;
    record.level = level;
    record.arg_count = static_cast<std::uint8_t>(sizeof...(Args));
    std::size_t i = 0;
    ((record.args[i++] = to_arg(args)), ...);
    return ring_.try_push(record);
  }

  [[nodiscard]] bool try_pop(RtLogRecord& out) noexcept { return ring_.try_pop(out); }
  [[nodiscard]] std::uint64_t drops() const noexcept { return ring_.drops(); }

 private:
  template <class T>
  static RtLogArg to_arg(T v) noexcept {
    RtLogArg a;
    if constexpr (std::same_as<T, RtNamed>) {
      a.kind = RtLogArg::Kind::named;
      a.value.u = v.value;
      a.name = v.name;
    } else if constexpr (std::is_floating_point_v<T>) {
      a.kind = RtLogArg::Kind::real;
      a.value.d = static_cast<double>(v);
    } else if constexpr (std::is_enum_v<T>) {
      a.kind = RtLogArg::Kind::signed_int;
      a.value.i = static_cast<std::int64_t>(v);
    } else if constexpr (std::is_signed_v<T>) {
      a.kind = RtLogArg::Kind::signed_int;
      a.value.i = static_cast<std::int64_t>(v);
    } else {
      a.kind = RtLogArg::Kind::unsigned_int;
      a.value.u = static_cast<std::uint64_t>(v);
    }
    return a;
  }

  ipc::SpscRing<RtLogRecord, kCapacity> ring_;
};

// Formats a record's message (not its time or level). A malformed format string gives a
// message naming the problem instead of throwing.
[[nodiscard]] std::string format_rt_log_message(const RtLogRecord& record);

}  // namespace fsae::rt
