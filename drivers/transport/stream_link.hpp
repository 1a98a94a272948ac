#pragma once
// A byte stream to a device (serial port or TCP socket) as a state machine: closed -> open ->
// (lost) -> back-off -> open again, with counters. The opener says how to get a file
// descriptor; everything after that (poll with timeouts, reads, writes, reconnects) is shared.
// All calls here may block: reader and writer threads only, never the RT loop.

#include <cstdint>
#include <functional>
#include <span>
#include <string>

#include "drivers/transport/link_counters.hpp"
#include "drivers/transport/reconnect_policy.hpp"

namespace fsae::drivers {

class StreamLink {
 public:
  // Returns an open, non-blocking fd, or -1 with `error` set to a message naming the device.
  using Opener = std::function<int(std::string& error)>;

  StreamLink(std::string name, Opener opener, const BackoffParams& backoff);
  StreamLink(const StreamLink&) = delete;
  StreamLink& operator=(const StreamLink&) = delete;
  ~StreamLink();

  // Opens the link if it is closed and its back-off has passed, then waits up to timeout_ms for
  // bytes. data: `bytes` were read into buf. timeout: open, nothing arrived. closed: not
  // open (it slept until the next attempt or the timeout, whichever came first) or just lost.
  ReadResult read_blocking(std::span<std::uint8_t> buf, int timeout_ms);

  // Writes everything or fails (timeout, error, not open); a failure closes the link.
  bool write_all_blocking(std::span<const std::uint8_t> bytes, int timeout_ms);

  // Opens now if closed, ignoring the back-off; false (with last_error()) on failure.
  bool open_blocking();
  void close();

  [[nodiscard]] LinkState state() const noexcept { return state_; }
  [[nodiscard]] const LinkCounters& counters() const noexcept { return counters_; }
  [[nodiscard]] const std::string& last_error() const noexcept { return last_error_; }
  [[nodiscard]] const std::string& name() const noexcept { return name_; }

 private:
  bool try_open(std::int64_t now_ns);
  void lose(std::int64_t now_ns, const std::string& why);

  std::string name_;
  Opener opener_;
  ReconnectPolicy policy_;
  int fd_ = -1;
  LinkState state_ = LinkState::closed;
  LinkCounters counters_;
  std::string last_error_;
};

}  // namespace fsae::drivers
