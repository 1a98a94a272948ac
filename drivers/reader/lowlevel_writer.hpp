#pragma once
// The low-level writer thread: drains the loop's actuator commands (an SpscRing of
// msg::ActuatorCommand, raw Arduino units) and sends them to the Arduino as the send policy
// says (lowlevel_send_policy.hpp): a new command as soon as the loop's wake-up arrives, the
// newest repeated every resend period while fresh, silence once commands go stale so the
// firmware's own timeout brakes. Each frame written is timed against the stamps it carries
// (loop release, newest IMU and GPS read) for the run's latency figures. Blocking by design:
// its own SCHED_FIFO thread below the loop, never the loop.

#include <array>
#include <atomic>
#include <cstdint>
#include <string_view>

#include "drivers/lowlevel/lowlevel_encoder.hpp"
#include "drivers/reader/lowlevel_send_policy.hpp"
#include "drivers/reader/wake_signal.hpp"
#include "drivers/transport/stream_link.hpp"
#include "ipc/spsc_ring.hpp"
#include "msg/actuator_command.hpp"
#include "rt/clock.hpp"
#include "rt/latency_histogram.hpp"

namespace fsae::drivers {

struct LowLevelWriterCounters {
  std::uint64_t frames_sent = 0;
  std::uint64_t rejected = 0;      // commands the encoder refused (out of range): never sent
  std::uint64_t stale_cycles = 0;  // decisions with no fresh command: nothing sent
  std::uint64_t write_failures = 0;
  std::uint64_t commands_seen = 0;  // drained from the ring
};

// Latencies of the frames written, from the stamps of the command each one carried.
// Bounds: 100 ms for the loop's and the IMU's (targets of 1 ms and one period + 1 ms), 500 ms
// for the GPS's (a 5 Hz fix is up to 200 ms old by design, plus the receiver's own latency).
struct WriterLatency {
  WriterLatency() : release_to_write(100'000), imu_to_write(100'000), gps_to_write(500'000) {}
  rt::LatencyHistogram release_to_write;
  rt::LatencyHistogram imu_to_write;
  rt::LatencyHistogram gps_to_write;
};

template <std::size_t Capacity>
class LowLevelWriter {
 public:
  using Ring = ipc::SpscRing<msg::ActuatorCommand, Capacity>;

  // Latencies are recorded for commands of loop cycle `latency_from_cycle` on (the loop's
  // warm-up excluded, as from its own figures).
  LowLevelWriter(Ring& commands, StreamLink& link, WakeSignal& wake, const SendPolicyConfig& policy,
                 int write_timeout_ms, std::uint64_t latency_from_cycle = 0)
      : commands_(commands),
        link_(link),
        wake_(wake),
        policy_(policy),
        write_timeout_ms_(write_timeout_ms),
        latency_from_cycle_(latency_from_cycle) {}

  // One decision at now_ns: drain the ring, send if the policy says so. Returns the bytes
  // sent ("" when nothing), for tests and logs. Sets *next_wake_ns when given.
  std::string_view step_blocking(std::int64_t now_ns, std::int64_t* next_wake_ns = nullptr) {
    msg::ActuatorCommand c{};
    while (commands_.try_pop(c)) {
      policy_.on_command(c);
      ++counters_.commands_seen;
    }
    const SendDecision d = policy_.decide(now_ns);
    if (next_wake_ns != nullptr) *next_wake_ns = d.next_wake_ns;
    if (!d.send) {
      if (d.stale) ++counters_.stale_cycles;
      return {};
    }
    const lowlevel::EncodeResult r = lowlevel::encode_frame(d.command, frame_);
    if (!r.ok()) {
      ++counters_.rejected;
      policy_.on_rejected();
      return {};
    }
    const auto* bytes = reinterpret_cast<const std::uint8_t*>(frame_.data());
    if (!link_.write_all_blocking({bytes, r.size}, write_timeout_ms_)) {
      ++counters_.write_failures;
      return {};
    }
    ++counters_.frames_sent;
    if (d.first_send) record_latency(d.source, rt::monotonic_now_ns());
    return {frame_.data(), r.size};
  }

  // The thread's body until the flag is raised: decide, then sleep until the loop's next
  // wake-up or the policy's next deadline, whichever comes first. Counters and latencies are
  // the thread's: read them after it has been joined.
  // A lost port is reopened at most every kReopenGapNs (the reader's own link reopens too).
  void run_blocking(const std::atomic<bool>& stop_requested) {
    constexpr std::int64_t kReopenGapNs = 200'000'000;
    std::int64_t next_reopen_ns = 0;
    while (!stop_requested.load(std::memory_order_relaxed)) {
      const std::uint32_t seen = wake_.sequence();
      if (link_.state() != LinkState::open && rt::monotonic_now_ns() >= next_reopen_ns) {
        (void)link_.open_blocking();
        next_reopen_ns = rt::monotonic_now_ns() + kReopenGapNs;
      }
      std::int64_t next_wake_ns = 0;
      (void)step_blocking(rt::monotonic_now_ns(), &next_wake_ns);
      // Bounded, so a stop request is seen within 100 ms even with no command at all.
      const std::int64_t cap = rt::monotonic_now_ns() + 100'000'000;
      (void)wake_.wait_until_blocking(seen, next_wake_ns < cap ? next_wake_ns : cap);
    }
  }

  [[nodiscard]] const LowLevelWriterCounters& counters() const noexcept { return counters_; }
  [[nodiscard]] const WriterLatency& latency() const noexcept { return latency_; }

 private:
  void record_latency(const msg::ActuatorCommand& c, std::int64_t written_ns) noexcept {
    if (c.cycle < latency_from_cycle_) return;
    if (c.release_ns > 0) latency_.release_to_write.record_ns(written_ns - c.release_ns);
    if (c.imu_read_ns > 0) latency_.imu_to_write.record_ns(written_ns - c.imu_read_ns);
    if (c.gps_read_ns > 0) latency_.gps_to_write.record_ns(written_ns - c.gps_read_ns);
  }

  Ring& commands_;
  StreamLink& link_;
  WakeSignal& wake_;
  LowLevelSendPolicy policy_;
  int write_timeout_ms_;
  std::uint64_t latency_from_cycle_;
  std::array<char, lowlevel::kMaxFrameBytes> frame_{};
  LowLevelWriterCounters counters_;
  WriterLatency latency_;
};

}  // namespace fsae::drivers
