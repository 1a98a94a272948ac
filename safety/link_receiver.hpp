#pragma once
// The car's end of the heartbeat link: authenticates base-station datagrams and drops, with a
// counter each, everything of the IEC 61784-3 classes (research/safety-supervisors.md §3.3):
// corruption (bad MAC), repetition (replay), incorrect sequence (reorder), delay (stale),
// masquerade (MAC, type), addressing (wrong car), plus truncated and oversized datagrams.
// Pure: bytes and the receive time in, decisions out; allocation-free.
//
// Sessions: each base-station boot picks a random session id. A new session is adopted only
// from a heartbeat that echoes the car's own per-boot session (learned from our status
// replies), so datagrams recorded before this car boot can never be adopted; the sessions it
// replaced are remembered, so a replay of an earlier base session of this boot is dropped too.
// An authentic STOP is honoured from any session (stopping is always safe), but never adopts.
//
// Staleness without comparing two machines' clocks: every heartbeat echoes the send time of
// the newest status reply the base station has received from us, a time on *our* clock. A
// heartbeat was therefore sent after that time, and it is stale when that time is more than
// max_age ago (a challenge-response bound, research/safety-supervisors.md §5.3's handshake).
// An offset-tracking estimate of the sender's clock would let a delay grow with clock drift.

#include <array>
#include <bitset>
#include <cstdint>
#include <span>

#include "safety/heartbeat_wire.hpp"
#include "safety/supervisor.hpp"

namespace fsae::safety {

enum class RxResult : std::uint8_t {
  heartbeat = 0,  // accepted
  stop = 1,       // accepted
  truncated = 2,
  oversized = 3,
  bad_mac = 4,
  malformed = 5,
  wrong_car = 6,
  wrong_type = 7,  // authentic but not a base message (a reflected status)
  replay = 8,      // sequence already seen, or an old session of this car boot
  reorder = 9,     // older than the newest but not seen before
  stale = 10,      // arrived later than max_age
  unsynced = 11,   // new session not yet echoing our session id
};
inline constexpr int kRxResultCount = 12;
[[nodiscard]] const char* to_string(RxResult result) noexcept;

struct LinkReceiverConfig {
  std::uint32_t car_id = 0;
  std::int64_t max_age_ns = 0;  // bound on now - echoed status time
};

struct LinkCounters {
  std::array<std::uint64_t, kRxResultCount> by_result{};
  [[nodiscard]] std::uint64_t dropped() const noexcept;
  [[nodiscard]] std::uint64_t of(RxResult r) const noexcept {
    return by_result[static_cast<std::size_t>(r)];
  }
};

// What a status reply echoes: the newest authentic base datagram (accepted or unsynced).
struct EchoInfo {
  bool valid = false;
  std::uint64_t session = 0;
  std::uint64_t sequence = 0;
  std::int64_t send_time_ns = 0;
};

class LinkReceiver {
 public:
  static constexpr std::size_t kRetiredSessions = 16;
  static constexpr std::uint64_t kWindow = 64;          // sequences remembered for replay checks
  static constexpr std::uint64_t kQualityWindow = 256;  // datagrams in the quality average

  LinkReceiver(const LinkKey& key, const LinkReceiverConfig& config,
               std::uint64_t car_session) noexcept
      : key_(key), config_(config), car_session_(car_session) {}

  RxResult accept(std::span<const std::uint8_t> bytes, std::int64_t now_ns) noexcept;

  // The supervisor's view of the base station (requested_mode from the newest heartbeat).
  // `stop` holds if the newest message was a STOP or a STOP arrived since the last
  // consume_events(), so a STOP followed by a heartbeat in one batch still reaches the step.
  [[nodiscard]] BaseInputs base_inputs() const noexcept {
    BaseInputs b = base_;
    b.stop = b.stop || stop_since_step_;
    return b;
  }
  // Call after each supervisor step that used base_inputs().
  void consume_events() noexcept { stop_since_step_ = false; }
  [[nodiscard]] const LinkCounters& counters() const noexcept { return counters_; }
  [[nodiscard]] const EchoInfo& echo() const noexcept { return echo_; }
  [[nodiscard]] std::uint64_t session() const noexcept { return session_; }
  [[nodiscard]] std::uint64_t car_session() const noexcept { return car_session_; }
  // The round trip the base station measured on its own clock, from the newest datagram of
  // the adopted session (0 = not measured yet): for displays only, never a safety input.
  [[nodiscard]] std::int64_t base_rtt_ns() const noexcept { return base_rtt_ns_; }
  // Share of the heartbeats sent in the current session that arrived valid, in 1/1000.
  [[nodiscard]] std::uint16_t link_quality_permille() const noexcept;

 private:
  RxResult accept_stop(const Datagram& d, std::int64_t now_ns) noexcept;
  RxResult check_sequence(const Datagram& d, std::int64_t now_ns) noexcept;
  [[nodiscard]] bool stale(const Datagram& d, std::int64_t now_ns) const noexcept;
  void adopt(const Datagram& d, std::int64_t now_ns) noexcept;
  [[nodiscard]] bool retired(std::uint64_t session) const noexcept;
  RxResult count(RxResult r) noexcept;

  LinkKey key_;
  LinkReceiverConfig config_;
  std::uint64_t car_session_;
  BaseInputs base_;
  bool stop_since_step_ = false;
  LinkCounters counters_;
  EchoInfo echo_;
  bool have_session_ = false;
  std::uint64_t session_ = 0;
  std::uint64_t last_seq_ = 0;
  // Bit i: last_seq_ - i was accepted. A bitset, so shifts by the window or more are defined
  // (all clear) and test() past the window cannot be reached unnoticed (it throws).
  std::bitset<kWindow> seen_;
  std::array<std::uint64_t, kRetiredSessions> retired_{};
  std::size_t retired_next_ = 0;
  std::uint64_t quality_ok_ = 0;
  std::int64_t base_rtt_ns_ = 0;
  std::uint64_t quality_lost_ = 0;
};

}  // namespace fsae::safety
