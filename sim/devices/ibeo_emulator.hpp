#pragma once
// An IBEO Lux as a pure model: 0x2010 commands in, scans (0x2202), object lists (0x2221),
// command replies (0x2020) and errors/warnings (0x2030) out, time passed in. The TCP server
// around it is in sim/app.
//
// Scans: every 1/scan_hz (12.5 Hz at power-up; parameter 0x1102 = 3200, 6400 or 12800 sets
// 12.5, 25 or 50 Hz) by ray casting (lidar_raycast.hpp). The horizontal step doubles at
// 25 Hz and again at 50 Hz, as on the real sensor. After each scan, an object list with
// one object per box obstacle seen in that scan. Errors and warnings are sent when asked
// (inject_error_warning, for fsae-sim ctl). Output types follow parameter 0x1012 (active-low:
// bit 0 scans, bit 2 objects, bit 4 errors).

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "sim/devices/lidar_raycast.hpp"
#include "sim/devices/truth_history.hpp"

namespace fsae::sim {

struct IbeoRegisters {
  std::uint16_t error_1 = 0, error_2 = 0, warning_1 = 0, warning_2 = 0;
};

struct IbeoCounters {
  std::uint64_t scans = 0;
  std::uint64_t points = 0;
  std::uint64_t object_lists = 0;
  std::uint64_t commands = 0;
  std::uint64_t refused = 0;  // replies with the error bit
  std::uint64_t bad_frames = 0;
  std::uint64_t scans_skipped = 0;  // rotations lost while the caller fell behind (poll())
};

class IbeoEmulator {
 public:
  IbeoEmulator(const LidarParams& params, const Track& track, std::vector<Obstacle> obstacles,
               std::uint64_t seed, std::int64_t utc_at_zero_ns);

  void receive(std::span<const std::uint8_t> bytes, std::int64_t now_ns);
  void poll(std::int64_t now_ns, const TruthHistory& truth, std::string& out);
  void inject_error_warning(const IbeoRegisters& registers) {
    pending_errors_.push_back(registers);
  }
  // A client (re)connected: drop any half-received command.
  void reset_link() {
    input_.clear();
    discarding_ = false;
  }

  [[nodiscard]] double scan_hz() const { return static_cast<double>(frequency_) / 256.0; }
  [[nodiscard]] bool measuring() const { return measuring_; }
  [[nodiscard]] const IbeoCounters& counters() const { return counters_; }
  [[nodiscard]] const std::vector<LidarHit>& last_scan() const { return hits_; }

 private:
  void handle(const std::uint8_t* payload, std::size_t size, std::int64_t now_ns);
  void reply(std::uint16_t command, const std::string& extra = {});
  void refuse(std::uint16_t command);
  void frame(std::string& out, std::uint16_t type, const std::string& payload, std::int64_t now_ns);
  void emit_scan(std::int64_t start_ns, std::int64_t end_ns, const Truth& t, std::string& out);
  void emit_objects(std::int64_t start_ns, const Truth& t, std::string& out);

  LidarParams p_;
  LidarRaycaster caster_;
  Rng rng_;
  std::int64_t utc_at_zero_ns_;
  std::uint32_t frequency_ = 3200;  // 1/256 Hz
  std::uint32_t output_flags_ = 0;  // active-low enables
  bool measuring_ = true;           // a Lux streams from power-up
  // poll() casts at most this many overdue rotations; older ones are skipped.
  static constexpr std::int64_t kMaxScansBehind = 2;
  std::int64_t next_scan_ns_ = 0;
  std::uint16_t scan_number_ = 0;
  std::vector<std::uint16_t> object_age_;
  std::string input_;
  bool discarding_ = false;
  std::string replies_;  // payloads already framed
  std::int64_t reply_time_ns_ = 0;
  std::vector<IbeoRegisters> pending_errors_;
  std::vector<LidarHit> hits_;
  IbeoCounters counters_;
};

}  // namespace fsae::sim
