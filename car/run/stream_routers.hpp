#pragma once
// What each device's reader does with a parsed message: stamp it with its read time and push
// it into its ring (the GPS's sentences go through the epoch assembler first). One template for
// fsae-control's rings and fsae-replay's queues, so both see the same messages from the same
// bytes. A Targets type has the rings as members (gps; imu; scans, objects; lowlevel_status,
// lowlevel_errors), each with value_type, try_push and try_push_with (ipc::SpscRing's).

#include <cstdint>
#include <optional>
#include <type_traits>

#include "drivers/ibeo/ibeo_messages.hpp"
#include "drivers/lowlevel/lowlevel_messages.hpp"
#include "drivers/nmea/gps_epoch.hpp"
#include "drivers/reader/device_reader.hpp"
#include "drivers/xsens/xsens_messages.hpp"
#include "msg/cycle_record.hpp"

namespace fsae::car {

// A ring that numbers every push attempt and reports a refused one (its stream and index) to
// on_drop, so a replay can remove exactly the messages the loop never saw.
template <class Ring, class OnDrop>
struct NumberedRing {
  using value_type = typename Ring::value_type;
  Ring* ring;
  msg::RunStream stream;
  OnDrop on_drop;
  std::uint64_t attempts = 0;

  template <class Fill>
  [[nodiscard]] bool try_push_with(Fill&& fill) noexcept {
    const std::uint64_t index = attempts++;
    if (ring->try_push_with(fill)) return true;
    on_drop(stream, index);
    return false;
  }
  [[nodiscard]] bool try_push(const value_type& item) noexcept {
    return try_push_with([&item](value_type& slot) noexcept { slot = item; });
  }
};

template <class Targets>
struct GpsRouter {
  Targets* to;
  drivers::nmea::GpsEpochAssembler* epochs;
  template <class M>
  bool operator()(std::int64_t rx_ns, const M& m) {
    namespace nmea = drivers::nmea;
    M stamped = m;
    if constexpr (std::is_same_v<M, nmea::Gga> || std::is_same_v<M, nmea::Rmc>) {
      stamped.rx_time_ns = rx_ns;
      std::optional<nmea::GpsEpoch> e;
      if constexpr (std::is_same_v<M, nmea::Gga>) e = epochs->on_gga(stamped);
      if constexpr (std::is_same_v<M, nmea::Rmc>) e = epochs->on_rmc(stamped);
      return !e || to->gps.try_push(*e);
    } else if constexpr (std::is_same_v<M, nmea::Gst>) {
      stamped.rx_time_ns = rx_ns;
      epochs->on_gst(stamped);
    }
    return true;
  }
};

template <class Targets>
struct ImuRouter {
  Targets* to;
  template <class M>
  bool operator()(std::int64_t rx_ns, const M& m) {
    return drivers::stamp_and_push(to->imu, rx_ns, m);
  }
};

template <class Targets>
struct LidarRouter {
  Targets* to;
  template <class M>
  bool operator()(std::int64_t rx_ns, const M& m) {
    if constexpr (std::is_same_v<M, drivers::ibeo::IbeoScan>) {
      return drivers::stamp_and_push(to->scans, rx_ns, m);
    }
    if constexpr (std::is_same_v<M, drivers::ibeo::IbeoObjectList>) {
      return drivers::stamp_and_push(to->objects, rx_ns, m);
    }
    return true;
  }
};

template <class Targets>
struct LowLevelRouter {
  Targets* to;
  template <class M>
  bool operator()(std::int64_t rx_ns, const M& m) {
    if constexpr (std::is_same_v<M, drivers::lowlevel::Status>) {
      return drivers::stamp_and_push(to->lowlevel_status, rx_ns, m);
    }
    if constexpr (std::is_same_v<M, drivers::lowlevel::ErrorReport>) {
      return drivers::stamp_and_push(to->lowlevel_errors, rx_ns, m);
    }
    return true;
  }
};

}  // namespace fsae::car
