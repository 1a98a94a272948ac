#pragma once
// ControlCycle's insides, shared by its source files (control_cycle.cpp: the step and its
// inputs; cycle_commands.cpp: operator commands and modes; cycle_maps.cpp: the map double
// buffer and the recording). Everything is allocated in the constructor.

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "car/adapt/sightings.hpp"
#include "car/cycle/control_cycle.hpp"
#include "control/control_step.hpp"
#include "control/localisation/landmark_offset.hpp"
#include "control/map/recorder.hpp"
#include "estimation/eskf/eskf.hpp"
#include "estimation/objects/dynamic_fence_posts.hpp"
#include "estimation/road_edges/road_edges.hpp"

namespace fsae::car {

struct ControlCycle::Impl {
  explicit Impl(const CycleConfig& c);

  // --- cycle_commands.cpp
  void handle_commands(std::int64_t now_ns, const CycleInputs& in, CycleOutputs& out) noexcept;
  void handle(std::int64_t now_ns, const msg::OperatorCommand& c, CycleOutputs& out) noexcept;
  void reply(std::int64_t now_ns, std::uint32_t seq, msg::Refusal r, const char* text,
             CycleOutputs& out) noexcept;
  void set_mode(std::int64_t now_ns, const msg::OperatorCommand& c, CycleOutputs& out) noexcept;
  void manual_command(std::int64_t now_ns, double dt_s, control::ActuatorCommand& cmd) noexcept;

  // --- cycle_maps.cpp
  void take_offered_map(std::int64_t now_ns, CycleOutputs& out) noexcept;
  void record(const estimation::NavEstimate& e) noexcept;
  void record_sighting(const drivers::ibeo::IbeoObjectList& list) noexcept;
  // False when nothing was recorded (the recorder never started).
  bool end_recording(CycleOutputs& out) noexcept;
  [[nodiscard]] const control::PreparedMap& active_map() const noexcept;

  // --- control_cycle.cpp
  void on_gps(const drivers::nmea::GpsEpoch& epoch) noexcept;
  void on_imu(const drivers::xsens::XsensData& data) noexcept;
  void on_scan(const drivers::ibeo::IbeoScan& scan) noexcept;
  void on_objects(const drivers::ibeo::IbeoObjectList& list) noexcept;
  void feed_in_time_order(const CycleInputs& in) noexcept;
  void judge_devices(std::int64_t now_ns, const CycleInputs& in) noexcept;
  [[nodiscard]] bool degraded() const noexcept;
  [[nodiscard]] std::int64_t lidar_utc_at_zero(const drivers::ibeo::IbeoObjectList& l) noexcept;
  void fill_state(std::int64_t now_ns, const estimation::NavEstimate& e,
                  CycleOutputs& out) noexcept;

  CycleConfig cfg;
  control::ControlConfig control_config;
  std::int64_t watchdog_max_age_ns;
  std::int64_t manual_max_age_ns;
  std::array<std::int64_t, msg::kDeviceCount> stale_after_ns{};

  estimation::Eskf eskf;
  estimation::RoadEdgeDetector edges;
  estimation::DynamicFencePosts posts;
  control::map::MapRecorder recorder;
  std::optional<estimation::GeoFrame> run_frame;

  // Scratch for one scan or object list, sized once.
  std::vector<estimation::LidarScanPoint> scan_points;
  std::size_t scan_point_count = 0;
  std::vector<estimation::ObjectPoint> object_points;
  std::vector<control::map::EnuPoint> seen;

  // Landmarks while recording: running means of sightings (bench_drive_main's way, 2026-12).
  struct Landmark {
    double sum_e = 0, sum_n = 0;
    int hits = 0;
  };
  std::vector<Landmark> landmarks;
  std::size_t landmark_count = 0;
  bool recording_started = false;
  std::int64_t recorded_edges_ns = -1;  // the scan whose road edges the recorder has

  // The map double buffer: the loop reads `active`; offer_map_blocking writes the other slot.
  enum Offer : int { offer_none = 0, offer_preparing = 1, offer_ready = 2, offer_rejected = 3 };
  std::array<std::unique_ptr<control::PreparedMap>, 2> slots;
  std::unique_ptr<control::PreparedMap> empty_map;
  std::array<std::uint32_t, 2> slot_generation{};
  std::atomic<int> active{-1};
  std::atomic<int> offer{offer_none};
  std::array<char, msg::OperatorReply::kTextBytes> offer_error{};
  // The offer's generation, written before `offer` is released (ready or rejected).
  std::uint32_t offer_generation = 0;
  std::optional<adapt::MapFrames> frames;  // run frame -> the active map's
  bool load_pending = false;
  std::uint32_t load_seq = 0;

  // The recording hand-off.
  std::unique_ptr<msg::Map> recorded;
  std::atomic<bool> recording_held{false};
  bool held_seen = false;  // recording_held as this step read it (once, at its start)

  // Control.
  control::ControlState control_state;
  control::ControlOutput control_out;
  control::localisation::LandmarkOffsetState offset;
  msg::CarMode mode = msg::CarMode::idle;
  std::uint16_t laps_target = 1;
  bool run_done = false;
  std::uint32_t cycle_reasons = 0;  // the cycle's own emergency bits, latched until idle/stopped
  control::supervision::SafetyGate gate;
  bool in_fresh_status = false;
  std::uint8_t last_watchdog_state = 255;
  double gated_steering = 0;
  double route_offset_m = 0;  // the car from the route's curve, + left  // the steering last
                              // commanded with the gate open

  // Manual drive.
  bool have_manual = false;
  msg::OperatorCommand manual{};
  double manual_steering = 0, manual_throttle = 0;

  // Devices.
  std::array<std::int64_t, msg::kDeviceCount> last_message_ns{};
  std::array<std::int64_t, msg::kDeviceCount> streaming_since_ns{};
  std::array<bool, msg::kDeviceCount> seen_message{};
  std::array<msg::DeviceHealth, msg::kDeviceCount> health{};

  // Estimation inputs and what the command was computed from.
  estimation::ImuInput last_imu{};
  std::int64_t newest_imu_read_ns = 0;
  std::int64_t newest_gps_read_ns = 0;
  std::optional<std::int64_t> utc_at_zero_ns;
  bool clock_from_scans = false;
  estimation::RoadEdges road_edges{};
  std::uint64_t scans_processed = 0;
  estimation::NavEstimate estimate{};

  std::uint64_t cycle = 0;
  bool has_time = false;
  std::int64_t last_now_ns = 0;
};

// The cycle's own emergency causes, above control's EmergencyReason bits.
inline constexpr std::uint32_t kCycleEmergencyShift = 8;

}  // namespace fsae::car
