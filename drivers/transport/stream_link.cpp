#include "drivers/transport/stream_link.hpp"

#include <poll.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "rt/clock.hpp"

namespace fsae::drivers {

StreamLink::StreamLink(std::string name, Opener opener, const BackoffParams& backoff)
    : name_(std::move(name)), opener_(std::move(opener)), policy_(backoff) {}

StreamLink::~StreamLink() {
  close();
}

void StreamLink::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  if (state_ == LinkState::open) state_ = LinkState::closed;
}

bool StreamLink::try_open(std::int64_t now_ns) {
  std::string error;
  const int fd = opener_(error);
  if (fd < 0) {
    ++counters_.open_failures;
    last_error_ = error;
    policy_.on_failure(now_ns);
    state_ = LinkState::backoff;
    return false;
  }
  fd_ = fd;
  if (counters_.opens > 0) ++counters_.reconnects;
  ++counters_.opens;
  policy_.on_success();
  state_ = LinkState::open;
  return true;
}

bool StreamLink::open_blocking() {
  if (state_ == LinkState::open) return true;
  return try_open(rt::monotonic_now_ns());
}

void StreamLink::lose(std::int64_t now_ns, const std::string& why) {
  ::close(fd_);
  fd_ = -1;
  ++counters_.disconnects;
  last_error_ = name_ + ": " + why;
  policy_.on_failure(now_ns);
  state_ = LinkState::backoff;
}

ReadResult StreamLink::read_blocking(std::span<std::uint8_t> buf, int timeout_ms) {
  ReadResult r;
  std::int64_t now = rt::monotonic_now_ns();
  if (state_ != LinkState::open) {
    if (!policy_.may_attempt(now) || !try_open(now)) {
      // Sleep until the next attempt is due or the caller's timeout, so a reader loop on a
      // vanished device never spins.
      const std::int64_t wake = std::min(policy_.next_attempt_ns(),
                                         now + static_cast<std::int64_t>(timeout_ms) * 1'000'000);
      if (wake > now) rt::sleep_until_ns_blocking(wake);
      r.status = ReadStatus::closed;
      return r;
    }
  }
  pollfd p{fd_, POLLIN, 0};
  const int n = ::poll(&p, 1, timeout_ms);
  now = rt::monotonic_now_ns();
  if (n == 0 || (n < 0 && errno == EINTR)) {
    ++counters_.timeouts;
    r.status = ReadStatus::timeout;
    return r;
  }
  if (n < 0) {
    r.error = errno;
    lose(now, std::string("poll: ") + std::strerror(r.error));
    r.status = ReadStatus::closed;
    return r;
  }
  const ssize_t got = ::read(fd_, buf.data(), buf.size());
  r.rx_time_ns = rt::monotonic_now_ns();
  if (got > 0) {
    counters_.bytes_rx += static_cast<std::uint64_t>(got);
    r.status = ReadStatus::data;
    r.bytes = static_cast<std::size_t>(got);
    return r;
  }
  if (got < 0 && (errno == EAGAIN || errno == EINTR)) {
    r.status = ReadStatus::timeout;  // readiness without data (a spurious wake-up)
    return r;
  }
  // 0 bytes after POLLIN: the peer closed (TCP) or the device went away (a pty's master closed
  // reads as EIO, a vanished USB serial adapter as EIO or 0).
  r.error = got < 0 ? errno : 0;
  lose(now,
       got < 0 ? std::string("read: ") + std::strerror(r.error) : std::string("end of stream"));
  r.status = ReadStatus::closed;
  return r;
}

bool StreamLink::write_all_blocking(std::span<const std::uint8_t> bytes, int timeout_ms) {
  if (state_ != LinkState::open) {
    ++counters_.write_failures;
    return false;
  }
  const std::int64_t deadline =
      rt::monotonic_now_ns() + static_cast<std::int64_t>(timeout_ms) * 1'000'000;
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
    if (n > 0) {
      done += static_cast<std::size_t>(n);
      counters_.bytes_tx += static_cast<std::uint64_t>(n);
      continue;
    }
    if (n < 0 && errno != EAGAIN && errno != EINTR) {
      ++counters_.write_failures;
      lose(rt::monotonic_now_ns(), std::string("write: ") + std::strerror(errno));
      return false;
    }
    const std::int64_t left_ms = (deadline - rt::monotonic_now_ns()) / 1'000'000;
    pollfd p{fd_, POLLOUT, 0};
    if (left_ms <= 0 || ::poll(&p, 1, static_cast<int>(left_ms)) <= 0) {
      ++counters_.write_failures;
      last_error_ = name_ + ": write timed out after " + std::to_string(timeout_ms) + " ms";
      return false;
    }
  }
  return true;
}

}  // namespace fsae::drivers
