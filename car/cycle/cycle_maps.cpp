// The map double buffer (offered off the loop, swapped in at a cycle boundary while the car is
// at rest) and the recording: waypoints from the fused position, landmarks from the lidar.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "car/cycle/cycle_state.hpp"
#include "car/cycle/lap_closing.hpp"
#include "control/map/map_build.hpp"

namespace fsae::car {
namespace {

// What makes a map drivable, named; "" when it is.
std::string check_map(const msg::Map& m) {
  namespace cm = control::map;
  if (!m.has_datum) return "map has no datum";
  if (const cm::Status s = cm::check_datum(m.datum); !s.ok()) return s.error;
  if (m.waypoint_count < 2 || m.waypoint_count > msg::kMaxWaypoints) {
    return "map has " + std::to_string(m.waypoint_count) + " waypoints (2.." +
           std::to_string(msg::kMaxWaypoints) + ")";
  }
  if (m.fence_count > msg::kMaxFencePosts) return "map fence_count out of range";
  if (m.detected_count > msg::kMaxDetectedPosts) return "map detected_count out of range";
  for (std::size_t i = 0; i < m.waypoint_count; ++i) {
    if (const cm::Status s = cm::check_point(m.waypoints[i].pos); !s.ok()) {
      return "waypoint " + std::to_string(i) + ": " + s.error;
    }
    if (const cm::Status s = cm::check_speed_limit(m.waypoints[i].speed_limit_mps); !s.ok()) {
      return "waypoint " + std::to_string(i) + ": " + s.error;
    }
  }
  for (std::size_t i = 0; i < m.fence_count; ++i) {
    if (const cm::Status s = cm::check_point(m.fence_posts[i]); !s.ok()) {
      return "fence post " + std::to_string(i) + ": " + s.error;
    }
  }
  for (std::size_t i = 0; i < m.detected_count; ++i) {
    if (const cm::Status s = cm::check_point(m.detected_posts[i]); !s.ok()) {
      return "detected post " + std::to_string(i) + ": " + s.error;
    }
  }
  return "";
}

}  // namespace

std::string ControlCycle::offer_map_blocking(const msg::Map& map, std::uint32_t generation) {
  Impl& m = *impl_;
  int expected = Impl::offer_none;
  if (!m.offer.compare_exchange_strong(expected, Impl::offer_preparing,
                                       std::memory_order_acq_rel)) {
    return "busy: another map is offered and not yet taken by the loop";
  }
  // While an offer is pending the loop never swaps, so the inactive slot is ours alone.
  const int a = m.active.load(std::memory_order_acquire);
  const std::size_t slot = a == 0 ? 1 : 0;
  std::string error = check_map(map);
  m.offer_generation = generation;
  if (!error.empty()) {
    std::snprintf(m.offer_error.data(), m.offer_error.size(), "%s", error.c_str());
    m.offer.store(Impl::offer_rejected, std::memory_order_release);
    return error;
  }
  if (const control::map::Status s = control::prepare_map(map, m.control_config, *m.slots[slot]);
      !s.ok()) {
    std::snprintf(m.offer_error.data(), m.offer_error.size(), "%s", s.error.c_str());
    m.offer.store(Impl::offer_rejected, std::memory_order_release);
    return s.error;
  }
  m.slot_generation[slot] = generation;
  m.offer.store(Impl::offer_ready, std::memory_order_release);
  return "";
}

void ControlCycle::Impl::take_offered_map(std::int64_t now_ns, CycleOutputs& out) noexcept {
  // Read once, and reported: fsae-replay offers the same map before the same cycle.
  const int state = offer.load(std::memory_order_acquire);
  out.offer_seen = static_cast<OfferSeen>(state);
  out.offer_generation = state == offer_ready || state == offer_rejected ? offer_generation : 0;
  if (state == offer_rejected) {
    if (load_pending) reply(now_ns, load_seq, msg::Refusal::map_invalid, offer_error.data(), out);
    load_pending = false;
    offer.store(offer_none, std::memory_order_release);
    return;
  }
  if (state != offer_ready) return;
  if (mode != msg::CarMode::idle && mode != msg::CarMode::stopped) {
    // Offered while driving (no load_map asked for it): never swapped under a run.
    if (load_pending) {
      reply(now_ns, load_seq, msg::Refusal::not_in_this_mode, "map arrived while driving", out);
    }
    load_pending = false;
    offer.store(offer_none, std::memory_order_release);
    return;
  }
  const int a = active.load(std::memory_order_relaxed);
  const int next = a == 0 ? 1 : 0;
  const control::PreparedMap& pm = *slots[static_cast<std::size_t>(next)];
  active.store(next, std::memory_order_release);
  // The map's frame from the run's; a run frame comes with the first fix (or the config).
  if (run_frame) {
    frames.emplace(adapt::MapFrames{*run_frame, control::map::LocalFrame(pm.map.datum)});
  }
  control_state = {};
  offset = {};
  run_done = false;
  if (load_pending) {
    char text[msg::OperatorReply::kTextBytes];
    std::snprintf(text, sizeof text, "map %u loaded: %zu waypoints, %zu landmarks",
                  slot_generation[static_cast<std::size_t>(next)], pm.map.waypoint_count,
                  pm.map.detected_count);
    reply(now_ns, load_seq, msg::Refusal::accepted, text, out);
  }
  load_pending = false;
  offer.store(offer_none, std::memory_order_release);
}

const control::PreparedMap& ControlCycle::Impl::active_map() const noexcept {
  const int a = active.load(std::memory_order_relaxed);
  return a < 0 ? *empty_map : *slots[static_cast<std::size_t>(a)];
}

void ControlCycle::Impl::record(const estimation::NavEstimate& e) noexcept {
  if (e.stale() || !run_frame) return;
  const estimation::Geodetic g = run_frame->to_geodetic({e.east_m, e.north_m, 0});
  if (!recording_started) {
    recording_started =
        recorder.start_rt({g.lat_deg, g.lon_deg}) == control::map::RecordError::none;
    return;
  }
  // A jump or a full map is counted by the recorder; recording goes on.
  (void)recorder.update_rt({g.lat_deg, g.lon_deg});
  if (road_edges.time_ns == recorded_edges_ns) return;  // this scan's edges are in already
  recorded_edges_ns = road_edges.time_ns;
  // The road edges this scan found, for the waypoints where they lie (issue 17 item 2: the
  // racing line's corridor), as seen from the recorded point, the antenna: the detection lies
  // the lidar's mount ahead of it plus the detection's own distance, and the lidar's lateral
  // offset (left positive) lengthens the left side and shortens the right.
  const double lidar_ahead_m = cfg.vehicle.lidar_from_antenna_x_m();
  const double lidar_left_m = cfg.vehicle.lidar_from_antenna_y_m();
  const auto see = [&](control::map::EdgeSide side, const estimation::EdgeEstimate& edge,
                       double from_antenna_m) {
    if (!edge.detected_this_scan || edge.stale) return;
    recorder.see_road_edge_rt(side, {g.lat_deg, g.lon_deg}, e.heading_rad,
                              lidar_ahead_m + edge.forward_m, edge.distance_m + from_antenna_m);
  };
  see(control::map::EdgeSide::left, road_edges.left, lidar_left_m);
  see(control::map::EdgeSide::right, road_edges.right, -lidar_left_m);
}

void ControlCycle::Impl::record_sighting(const drivers::ibeo::IbeoObjectList& list) noexcept {
  if (!recording_started || !run_frame) return;
  const estimation::NavEstimate e = eskf.estimate(list.rx_time_ns);
  const adapt::MapFrames f{*run_frame, control::map::LocalFrame(recorder.map().datum)};
  const adapt::SightingPose at = adapt::pose_at_sighting(e, f, list, lidar_utc_at_zero(list));
  const std::size_t n =
      adapt::place_objects(list, at, cfg.vehicle.lidar_from_antenna_x_m(),
                           cfg.vehicle.lidar_from_antenna_y_m(), cfg.limits.landmark_range_m, seen);
  for (std::size_t k = 0; k < n; ++k) {
    const control::map::EnuPoint& p = seen[k];
    const auto end = landmarks.begin() + static_cast<std::ptrdiff_t>(landmark_count);
    auto it = std::find_if(landmarks.begin(), end, [&](const Landmark& l) {
      return std::hypot(l.sum_e / l.hits - p.east_m, l.sum_n / l.hits - p.north_m) <
             cfg.limits.landmark_merge_m;
    });
    if (it == end) {
      if (landmark_count == landmarks.size()) continue;  // full: the rest are not kept
      *it = {};
      ++landmark_count;
    }
    it->sum_e += p.east_m, it->sum_n += p.north_m, ++it->hits;
  }
}

bool ControlCycle::Impl::end_recording(CycleOutputs& out) noexcept {
  recorder.stop();
  if (!recording_started) return false;  // nothing recorded
  recording_started = false;
  msg::Map& m = *recorded;
  m = recorder.map();
  for (std::size_t k = 0; k < landmark_count && m.detected_count < m.detected_posts.size(); ++k) {
    const Landmark& l = landmarks[k];
    if (l.hits >= cfg.limits.landmark_min_hits) {
      m.detected_posts[m.detected_count++] = {l.sum_e / l.hits, l.sum_n / l.hits};
    }
  }
  close_recorded_lap(m, cfg.control.recording.spacing_m);
  recording_held.store(true, std::memory_order_release);
  out.recording_ready = true;
  return true;
}

const msg::Map& ControlCycle::recorded_map() const noexcept {
  return *impl_->recorded;
}

void ControlCycle::release_recording() noexcept {
  impl_->recording_held.store(false, std::memory_order_release);
}

}  // namespace fsae::car
