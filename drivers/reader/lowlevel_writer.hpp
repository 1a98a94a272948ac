#pragma once
// The low-level writer thread's logic: drains actuator commands from the loop's ring and sends
// the newest to the Arduino every period (the original host sent every 50 ms). When the loop
// stops producing commands for longer than `stale_after_ns`, the writer stops sending, so the
// firmware's own 500 ms command timeout latches its emergency brake: a dead loop must never
// leave the last command being replayed. Pure apart from the StreamLink write.

#include <array>
#include <atomic>
#include <cstdint>
#include <string>

#include "drivers/lowlevel/lowlevel_encoder.hpp"
#include "drivers/transport/stream_link.hpp"
#include "ipc/spsc_ring.hpp"
#include "rt/clock.hpp"

namespace fsae::drivers {

struct TimedActuatorCommand {
  std::int64_t issued_ns = 0;  // CLOCK_MONOTONIC when the loop produced it
  lowlevel::ActuatorCommand command;
};

struct LowLevelWriterCounters {
  std::uint64_t frames_sent = 0;
  std::uint64_t rejected = 0;      // commands the encoder refused (out of range): never sent
  std::uint64_t stale_cycles = 0;  // periods with no fresh command: nothing sent
  std::uint64_t write_failures = 0;
};

template <std::size_t Capacity>
class LowLevelWriter {
 public:
  using Ring = ipc::SpscRing<TimedActuatorCommand, Capacity>;

  LowLevelWriter(Ring& commands, StreamLink& link, std::int64_t stale_after_ns,
                 int write_timeout_ms)
      : commands_(commands),
        link_(link),
        stale_after_ns_(stale_after_ns),
        write_timeout_ms_(write_timeout_ms) {}

  // One writer period at now_ns: take the newest command, send it if it is fresh and valid.
  // Returns what was sent ("" when nothing), for tests and logs.
  std::string_view step_blocking(std::int64_t now_ns) {
    TimedActuatorCommand c;
    while (commands_.try_pop(c)) {
      latest_ = c;
      have_ = true;
    }
    if (!have_ || now_ns - latest_.issued_ns > stale_after_ns_) {
      ++counters_.stale_cycles;
      return {};
    }
    const lowlevel::EncodeResult r = lowlevel::encode_frame(latest_.command, frame_);
    if (!r.ok()) {
      ++counters_.rejected;
      have_ = false;  // never retry a command the encoder refused
      return {};
    }
    const auto* bytes = reinterpret_cast<const std::uint8_t*>(frame_.data());
    if (!link_.write_all_blocking({bytes, r.size}, write_timeout_ms_)) {
      ++counters_.write_failures;
      return {};
    }
    ++counters_.frames_sent;
    return {frame_.data(), r.size};
  }

  // The writer thread's body: one step at every absolute period boundary (the original host
  // sent every 50 ms) until the flag is raised. Counters are the thread's: read them after it
  // has been joined.
  void run_blocking(std::int64_t period_ns, const std::atomic<bool>& stop_requested) {
    std::int64_t release = rt::monotonic_now_ns();
    while (!stop_requested.load(std::memory_order_relaxed)) {
      (void)step_blocking(rt::monotonic_now_ns());
      release += period_ns;
      const std::int64_t now = rt::monotonic_now_ns();
      if (release < now) release = now;  // a late writer skips ahead, it does not burst
      rt::sleep_until_ns_blocking(release);
    }
  }

  [[nodiscard]] const LowLevelWriterCounters& counters() const noexcept { return counters_; }

 private:
  Ring& commands_;
  StreamLink& link_;
  std::int64_t stale_after_ns_;
  int write_timeout_ms_;
  TimedActuatorCommand latest_;
  bool have_ = false;
  std::array<char, lowlevel::kMaxFrameBytes> frame_{};
  LowLevelWriterCounters counters_;
};

}  // namespace fsae::drivers
