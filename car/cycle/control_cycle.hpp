#pragma once
// The one control cycle of the car: everything the loop drained from its rings this period in,
// the actuator command, the vehicle state, the heartbeat's emergency code and the replies to
// operator commands out. fsae-control's loop, fsae-bench-drive, fsae-bench-estimation, the
// closed-loop tests and fsae-replay all run this same step, so what is measured is what drives.
//
// Pure: no clock (time is `now_ns`), no I/O, no threads, no allocation after construction, and
// deterministic: the same construction and the same sequence of step() inputs give the same
// outputs bit for bit (fsae-replay depends on it). It owns the estimators (ESKF, road edges,
// dynamic fence posts), the landmarks' correction, the control state, the map recorder and the
// current map, swapped by a double buffer (MapBuffer) at a cycle boundary.

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>

#include "car/cycle/cycle_config.hpp"
#include "drivers/ibeo/ibeo_messages.hpp"
#include "drivers/lowlevel/lowlevel_messages.hpp"
#include "drivers/nmea/gps_epoch.hpp"
#include "drivers/xsens/xsens_messages.hpp"
#include "estimation/eskf/eskf_types.hpp"
#include "estimation/road_edges/road_edges.hpp"
#include "msg/actuator_command.hpp"
#include "msg/map.hpp"
#include "msg/operator_command.hpp"
#include "msg/safety_records.hpp"
#include "msg/vehicle_state.hpp"

namespace fsae::car {

// The newest watchdog status the loop could read this cycle (the safety segment's seqlock).
struct SafetyInput {
  bool have = false;  // false: no segment attached or the read failed
  msg::WatchdogStatus status{};
};

// Every message the loop drained this cycle, oldest first per ring. Each message carries the
// CLOCK_MONOTONIC time its reader read it (rx_time_ns); the cycle never reads a clock.
struct CycleInputs {
  std::span<const drivers::nmea::GpsEpoch> gps;
  std::span<const drivers::xsens::XsensData> imu;
  std::span<const drivers::ibeo::IbeoScan> scans;
  std::span<const drivers::ibeo::IbeoObjectList> objects;
  std::span<const drivers::lowlevel::Status> lowlevel_status;
  std::span<const drivers::lowlevel::ErrorReport> lowlevel_errors;
  std::span<const msg::OperatorCommand> commands;
  SafetyInput safety;
  // The reader threads' view of each link (msg::Device order): absent, starting, streaming or
  // lost. Staleness (no message within the device's limit) is judged by the cycle itself.
  std::array<msg::DeviceHealth, msg::kDeviceCount> links{};
};

// One reply per command the loop can drain in a cycle: msg::kOperatorRingSlots (64), written
// again here so the pure cycle does not include the segment's IPC cells; tests/car asserts the
// two agree.
inline constexpr std::size_t kMaxRepliesPerCycle = 64;

// The cycle's own emergency causes (the heartbeat's emergency_code and VehicleState's
// emergency_reasons carry them beside control's supervision::EmergencyReason bits, 1..8).
// Latched until the operator sets idle or stopped.
enum CycleEmergency : std::uint32_t {
  emergency_cross_track = 1u << 8,      // autonomous: further than max_cross_track_m off the route
  emergency_device_degraded = 1u << 9,  // a configured device stale or lost while driving
};

// What the step saw of the map thread's offer when it read it (once per step); logged in each
// msg::CycleRecord.
enum class OfferSeen : std::uint8_t { none = 0, preparing = 1, ready = 2, rejected = 3 };

struct CycleOutputs {
  msg::ActuatorCommand command{};  // raw Arduino units, stamped (cycle, release, imu/gps read)
  msg::VehicleState state{};
  std::uint32_t emergency_code = 0;  // for the control heartbeat: 0 = none
  std::array<msg::OperatorReply, kMaxRepliesPerCycle> replies{};
  std::size_t reply_count = 0;
  // A load_map command arrived: the non-RT side should fill the MapBuffer from this slot of
  // the control segment (or the caller's map) and offer it. -1: none.
  int map_request_slot = -1;
  std::uint32_t map_request_generation = 0;
  // Record mode ended with a map: recorded_map() holds it until release_recording().
  bool recording_ready = false;
  // The two hand-offs from non-RT threads, as this step read them (each atomic once): the map
  // thread's offer (with its generation when ready or rejected) and whether the saver still
  // held the last recording. Logged per cycle, so fsae-replay reproduces both.
  OfferSeen offer_seen = OfferSeen::none;
  std::uint32_t offer_generation = 0;
  bool recording_held_seen = false;
  // The route this cycle followed, for the run's log and plots (msg::CycleRecord): the car's
  // offset from the route's curve (+ left; the one the cross-track limit judges) and the
  // controller's bearing minus the car's heading (+ = steer right). NaN when it follows none.
  double cross_track_m = 0;
  double heading_error_rad = 0;
};

class ControlCycle {
 public:
  // Allocates everything the cycle will ever use. Throws std::invalid_argument naming the key
  // of a config that cannot drive.
  explicit ControlCycle(const CycleConfig& config);
  ~ControlCycle();
  ControlCycle(const ControlCycle&) = delete;
  ControlCycle& operator=(const ControlCycle&) = delete;

  // RT: one cycle at now_ns (the loop's release). noexcept, allocation-free, no system call.
  void step(std::int64_t now_ns, const CycleInputs& in, CycleOutputs& out) noexcept;

  // --- Maps, non-RT side. A map is validated and prepared (speed profile) off the loop into
  // the inactive slot, then offered; the next step() swaps it in when the mode allows (idle or
  // stopped) and replies to the load_map command, or refuses it and keeps the previous map.
  // Returns "" when the map was accepted for offering, else what is wrong with it (named).
  [[nodiscard]] std::string offer_map_blocking(const msg::Map& map, std::uint32_t generation);

  // --- Recording, non-RT side: valid while recording_ready was reported and until released.
  [[nodiscard]] const msg::Map& recorded_map() const noexcept;
  void release_recording() noexcept;

  // --- For the benchmarks, logs and tests: what the last step() computed.
  [[nodiscard]] const estimation::NavEstimate& estimate() const noexcept;
  [[nodiscard]] const estimation::RoadEdges& road_edges() const noexcept;
  // Scans run through the road-edge detector so far, and the last one's points (lidar frame).
  [[nodiscard]] std::uint64_t scans_processed() const noexcept;
  [[nodiscard]] std::span<const estimation::LidarScanPoint> last_scan_points() const noexcept;
  // The landmarks' map-frame correction now (m, added to the fused position).
  [[nodiscard]] msg::EnuPoint landmark_offset() const noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace fsae::car
