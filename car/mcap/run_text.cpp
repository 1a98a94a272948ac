#include "car/mcap/run_text.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "car/adapt/gps_input.hpp"
#include "car/replay/replay_streams.hpp"
#include "msg/car_mode.hpp"

namespace fsae::mcap {

const char* stream_name(std::uint32_t stream) noexcept {
  static constexpr const char* kNames[msg::kRunStreamCount] = {
      "gps", "imu", "scans", "objects", "lowlevel_status", "lowlevel_errors", "commands"};
  return stream < msg::kRunStreamCount ? kNames[stream] : "?";
}

bool event_is_warning(const msg::RunEvent& e) noexcept {
  return e.kind == static_cast<std::uint32_t>(msg::RunEventKind::ring_drop);
}

std::string describe_event(const msg::RunEvent& e) {
  char b[200];
  using K = msg::RunEventKind;
  switch (static_cast<K>(e.kind)) {
    case K::command: {
      const msg::OperatorCommand& c = e.command;
      using C = msg::OperatorCommandKind;
      switch (static_cast<C>(c.kind)) {
        case C::set_mode:
          std::snprintf(b, sizeof b, "set_mode %s (laps %u, seq %u)",
                        msg::to_string(static_cast<msg::CarMode>(c.mode)),
                        static_cast<unsigned>(c.laps), c.seq);
          break;
        case C::load_map:
          std::snprintf(b, sizeof b, "load_map slot %u generation %u (seq %u)", c.map_slot,
                        c.map_generation, c.seq);
          break;
        case C::manual_drive:
          std::snprintf(b, sizeof b, "manual_drive steering %.3f throttle %.3f brake %.3f (seq %u)",
                        static_cast<double>(c.steering), static_cast<double>(c.throttle),
                        static_cast<double>(c.brake), c.seq);
          break;
        case C::save_recording:
          std::snprintf(b, sizeof b, "save_recording (seq %u)", c.seq);
          break;
        default:
          std::snprintf(b, sizeof b, "operator command of kind %u (seq %u)",
                        static_cast<unsigned>(c.kind), c.seq);
      }
      return b;
    }
    case K::ring_drop:
      std::snprintf(b, sizeof b, "the %s ring refused message %llu: the loop never saw it",
                    stream_name(e.stream), static_cast<unsigned long long>(e.index));
      return b;
    case K::map_offer:
      std::snprintf(b, sizeof b, "map offer generation %u taken (offer_seen %u)", e.generation,
                    e.detail);
      return b;
  }
  std::snprintf(b, sizeof b, "run event of unknown kind %u", e.kind);
  return b;
}

std::optional<RunDatum> find_datum(const std::filesystem::path& run_dir,
                                   const car::EventLog& events) {
  std::unique_ptr<car::ReplayStreams> s = car::open_replay_streams(run_dir);
  for (const msg::RunEvent& e : events.events) {
    if (e.kind == static_cast<std::uint32_t>(msg::RunEventKind::ring_drop) &&
        e.stream == static_cast<std::uint32_t>(msg::RunStream::gps)) {
      s->to.gps.dropped.push_back(e.index);
    }
  }
  std::sort(s->to.gps.dropped.begin(), s->to.gps.dropped.end());
  std::uint64_t index = 0;
  for (;;) {
    while (s->to.gps.items.empty()) {
      if (!s->gps->pump()) return std::nullopt;
    }
    const drivers::nmea::GpsEpoch epoch = s->to.gps.items.front();
    s->to.gps.items.pop_front();
    // ControlCycle::Impl::on_gps's rule, so the frame is the one the estimate was in.
    if (epoch.has_position) {
      const estimation::Geodetic g = car::adapt::geodetic_of(epoch);
      if (std::fabs(g.lat_deg) <= 90 && std::fabs(g.lon_deg) <= 180) return RunDatum{g, index};
    }
    ++index;
  }
}

}  // namespace fsae::mcap
