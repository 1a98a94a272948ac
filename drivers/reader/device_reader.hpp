#pragma once
// One reader thread per device: read bytes from its StreamLink, optionally tee them to a
// capture, feed the device's parser, and hand each message, stamped with the CLOCK_MONOTONIC
// time its read returned (the moment its last byte was in our hands), to a router that pushes
// it into the device's SpscRing. Ring-full drops and the link and parser counters are
// published through a Seqlock for the rest of the system. Blocking by design: it runs on its
// own SCHED_FIFO thread below the loop (design.md §3), never on the loop.

#include <array>
#include <atomic>
#include <cstdint>
#include <span>
#include <type_traits>

#include "drivers/capture/capture_format.hpp"
#include "drivers/parse_error.hpp"
#include "drivers/parser_counters.hpp"
#include "drivers/transport/stream_link.hpp"
#include "ipc/seqlock.hpp"

namespace fsae::drivers {

struct ReaderStatus {
  static constexpr std::uint32_t kLayoutVersion = 1;
  LinkState state = LinkState::closed;
  LinkCounters link;
  ParserCounters parser;
  std::int64_t last_rx_ns = 0;  // when the last message arrived; 0 = none yet
  std::uint64_t capture_write_failures = 0;
};
static_assert(std::is_trivially_copyable_v<ReaderStatus>);

// Router: bool(std::int64_t rx_time_ns, const M& message) for every message type M the parser
// emits (parse errors included); false means the ring was full and the message was dropped.
template <class Parser, class Router>
class DeviceReader {
 public:
  DeviceReader(StreamLink& link, Parser& parser, Router router, int read_timeout_ms,
               CaptureTee* tee = nullptr)
      : link_(link),
        parser_(parser),
        router_(std::move(router)),
        timeout_ms_(read_timeout_ms),
        tee_(tee) {}

  // One read (waiting up to the timeout) and everything it completed.
  void step_blocking() {
    const ReadResult r = link_.read_blocking(buffer_, timeout_ms_);
    if (r.status == ReadStatus::data) {
      const std::span<const std::uint8_t> bytes(buffer_.data(), r.bytes);
      if constexpr (!kTeesFrames) tee(r.rx_time_ns, bytes);
      parser_.feed(bytes, [&](const auto& message) {
        if constexpr (kTeesFrames) {
          if constexpr (!std::is_same_v<std::decay_t<decltype(message)>, ParseError>) {
            tee(r.rx_time_ns, parser_.current_frame());
          }
        }
        status_.last_rx_ns = r.rx_time_ns;
        if (!router_(r.rx_time_ns, message)) ++ring_drops_;
      });
    }
    publish();
  }

  // After the device's start-up succeeded (the first time and after every reconnect): the
  // parser starts afresh and the capture gets its zero-length "stream starts here" record, so
  // a replay resets its parser at the same byte. Start-up bytes are never captured.
  void start_stream(std::int64_t now_ns) {
    parser_.reset();
    tee(now_ns, {});
  }

  void run_blocking(const std::atomic<bool>& stop_requested) {
    while (!stop_requested.load(std::memory_order_relaxed)) step_blocking();
  }

  // Latest counters, from any thread.
  [[nodiscard]] const ipc::Seqlock<ReaderStatus>& status_cell() const noexcept { return cell_; }

 private:
  // A parser that hands out whole frames (the IBEO's) gets them captured one record each;
  // the others' captures hold each read exactly as it came.
  static constexpr bool kTeesFrames = requires(const Parser& p) { p.current_frame(); };

  void tee(std::int64_t rx_time_ns, std::span<const std::uint8_t> bytes) {
    if (tee_ != nullptr && !tee_->append(rx_time_ns, bytes)) ++status_.capture_write_failures;
  }

  void publish() {
    status_.state = link_.state();
    status_.link = link_.counters();
    status_.link.ring_drops = ring_drops_;
    status_.parser = parser_.counters();
    cell_.store(status_);
  }

  StreamLink& link_;
  Parser& parser_;
  Router router_;
  int timeout_ms_;
  CaptureTee* tee_;
  std::array<std::uint8_t, 4096> buffer_{};
  std::uint64_t ring_drops_ = 0;
  ReaderStatus status_;
  ipc::Seqlock<ReaderStatus> cell_;
};

// The usual router body: stamp the message and push it; a message type the ring's element
// cannot hold (a parse error, say) is accepted and ignored: the parser has counted it. A message
// that is the ring's element type is written straight into its slot (scans are 80 kB: a copy on
// a reader's stack would not fit).
template <class Ring, class M>
bool stamp_and_push(Ring& ring, std::int64_t rx_time_ns, const M& message) {
  using Item = typename Ring::value_type;
  if constexpr (std::is_same_v<Item, M>) {
    return ring.try_push_with([&](Item& slot) noexcept {
      slot = message;
      if constexpr (requires { slot.rx_time_ns; }) slot.rx_time_ns = rx_time_ns;
    });
  } else if constexpr (std::is_constructible_v<Item, M>) {
    M stamped = message;  // a small message into a variant element
    if constexpr (requires { stamped.rx_time_ns; }) stamped.rx_time_ns = rx_time_ns;
    return ring.try_push(Item(stamped));
  } else {
    return true;
  }
}

}  // namespace fsae::drivers
