#include "car/client/state_json.hpp"

#include <cmath>
#include <iterator>

#include "msg/car_mode.hpp"
#include "safety/supervisor.hpp"
#include "safety/trip_reason.hpp"

namespace fsae::car::client {
namespace {

constexpr const char* kHealth[] = {"absent", "starting", "streaming", "stale", "lost"};
constexpr const char* kDevices[] = {"gps", "imu", "lidar", "lowlevel"};
static_assert(std::size(kDevices) == msg::kDeviceCount);
// control::ControlMode's names, in its order (control/control_step.hpp); kept here so a client
// needs no control library.
constexpr const char* kControlModes[] = {"idle", "following", "stopping", "holding", "emergency"};
constexpr const char* kControlProcess[] = {"unknown", "running", "stopped", "dead"};

template <std::size_t N>
const char* name_in(const char* const (&names)[N], std::uint8_t v) {
  return v < N ? names[v] : "?";
}

double age_s(std::int64_t now_ns, std::int64_t stamp_ns) {
  return static_cast<double>(now_ns - stamp_ns) * 1e-9;
}

}  // namespace

nlohmann::ordered_json vehicle_state_json(const msg::VehicleState& s, std::int64_t now_ns) {
  nlohmann::ordered_json health = nlohmann::ordered_json::object();
  for (std::size_t i = 0; i < msg::kDeviceCount; ++i) {
    health[kDevices[i]] = name_in(kHealth, s.device_health[i]);
  }
  return {{"cycle", s.cycle},
          {"stamp_ns", s.stamp_ns},
          {"age_s", age_s(now_ns, s.stamp_ns)},
          {"car_mode", msg::to_string(static_cast<msg::CarMode>(s.car_mode))},
          {"control_mode", name_in(kControlModes, s.control_mode)},
          {"east_m", s.east_m},
          {"north_m", s.north_m},
          {"lat_deg", s.lat_deg},
          {"lon_deg", s.lon_deg},
          {"heading_rad", s.heading_rad},
          {"speed_mps", s.speed_mps},
          {"yaw_rate_radps", s.yaw_rate_radps},
          {"pos_sigma_m", s.pos_sigma_m},
          {"estimate_stale", s.estimate_stale != 0},
          {"cross_track_m", s.cross_track_m},
          {"heading_error_rad", std::isnan(s.heading_error_rad)
                                    ? nlohmann::ordered_json(nullptr)
                                    : nlohmann::ordered_json(s.heading_error_rad)},
          {"desired_speed_mps", s.desired_speed_mps},
          {"nearest_fence_m", s.nearest_fence_m},
          {"left_edge_m", s.left_edge_m},
          {"right_edge_m", s.right_edge_m},
          {"steering", s.steering},
          {"throttle", s.throttle},
          {"brake", s.brake},
          {"watchdog_state", s.watchdog_state},
          {"driving_allowed", s.driving_allowed != 0},
          {"emergency_reasons", s.emergency_reasons},
          {"causes_now", s.causes_now},
          {"next_waypoint", s.next_waypoint},
          {"laps", s.laps},
          {"waypoints", s.waypoints},
          {"map_generation", s.map_generation},
          {"device_health", health},
          {"compute_ns", s.compute_ns},
          {"deadline_misses", s.deadline_misses}};
}

nlohmann::ordered_json watchdog_status_json(const msg::WatchdogStatus& w, std::int64_t now_ns) {
  nlohmann::ordered_json j = {
      {"watchdog_pid", w.watchdog_pid},
      {"stamp_ns", w.stamp_ns},
      {"age_s", age_s(now_ns, w.stamp_ns)},
      {"cycles", w.cycles},
      {"state", safety::to_string(static_cast<safety::State>(w.state))},
      {"trip_reason", safety::to_string(static_cast<safety::TripReason>(w.trip_reason))},
      {"arm_step", safety::to_string(static_cast<safety::ArmStep>(w.arm_step))},
      {"mode", safety::to_string(static_cast<safety::Mode>(w.mode))},
      {"causes", w.causes},
      {"relay_closed", w.relay_closed != 0},
      {"brake_applied", w.brake_applied != 0},
      {"alarm", w.alarm != 0},
      {"driving_allowed", w.driving_allowed != 0},
      {"last_arm_fault", safety::to_string(static_cast<safety::ArmFault>(w.last_arm_fault))},
      {"control_process", name_in(kControlProcess, w.control_process)},
      {"link_quality", w.link_quality_permille * 1e-3},
      {"link_rtt_ms", w.link_rtt_ns > 0
                          ? nlohmann::ordered_json(static_cast<double>(w.link_rtt_ns) * 1e-6)
                          : nlohmann::ordered_json(nullptr)},
      {"trips", w.trips},
      {"arm_aborts", w.arm_aborts},
      {"rejected_go", w.rejected_go},
      {"rejected_reset", w.rejected_reset},
      {"control_emergency_code", w.control_emergency_code},
      {"readback_wired", w.readback_wired != 0},
      {"drive_power_sense", w.drive_power_sense != 0},
      {"brake_sense", w.brake_sense != 0},
      {"link_accepted", w.link_accepted},
      {"link_dropped", w.link_dropped},
      {"state_since_ns", w.state_since_ns},
      {"last_heartbeat_ns", w.last_heartbeat_ns}};
  return j;
}

}  // namespace fsae::car::client
