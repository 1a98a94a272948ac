#include "tests/safety/fault_inject/udp_proxy.hpp"

#include <poll.h>

#include "rt/clock.hpp"
#include "safety/link_peers.hpp"

namespace fsae::safety::test {

const char* to_string(Fault f) noexcept {
  switch (f) {
    case Fault::none:
      return "none";
    case Fault::drop_all:
      return "loss (all)";
    case Fault::random_loss:
      return "loss (random)";
    case Fault::corrupt:
      return "corruption";
    case Fault::duplicate:
      return "repetition";
    case Fault::reorder:
      return "wrong sequence";
    case Fault::delay:
      return "delay";
    case Fault::insert:
      return "insertion";
    case Fault::masquerade:
      return "masquerade";
    case Fault::wrong_car:
      return "wrong addressing";
    case Fault::replay:
      return "replay";
  }
  return "unknown";
}

UdpProxy::UdpProxy(const UdpPeer& watchdog, std::uint64_t seed, const LinkKey& key,
                   std::uint32_t car_id)
    : watchdog_(watchdog), rng_(seed), key_(key), car_id_(car_id) {
  thread_ = std::thread([this] { run(); });
}

UdpProxy::~UdpProxy() {
  stop_ = true;
  thread_.join();
}

void UdpProxy::set_fault(Fault f, double probability, int delay_ms) {
  std::lock_guard lock(mutex_);
  fault_ = f;
  probability_ = probability;
  delay_ms_ = delay_ms;
  injected_ = 0;
  genuine_ = 0;
  held_.clear();
  delayed_.clear();  // what a delay fault still holds is lost with it, not delivered later
  lost_in_a_row_ = 0;
}

bool UdpProxy::chance() {
  return std::uniform_real_distribution<double>(0.0, 1.0)(rng_) < probability_;
}

void UdpProxy::to_car(const std::uint8_t* data, std::size_t len, bool genuine, std::int64_t) {
  const std::int64_t before = rt::monotonic_now_ns();
  if (back_.send_to(watchdog_, std::span(data, len)) && genuine) {
    last_forward_done_ns_ = rt::monotonic_now_ns();
    last_forward_ns_ = before;
    ++genuine_;
    lost_in_a_row_ = 0;
  }
}

void UdpProxy::from_base(const std::uint8_t* data, std::size_t len, std::int64_t now) {
  std::lock_guard lock(mutex_);
  std::vector<std::uint8_t> bytes(data, data + len);
  switch (fault_) {
    case Fault::none:
      to_car(data, len, true, now);
      break;
    case Fault::drop_all:
      break;
    case Fault::random_loss:
      if (!chance()) to_car(data, len, true, now);
      break;
    case Fault::corrupt:
      if ((max_lost_in_a_row_ < 0 || lost_in_a_row_ < max_lost_in_a_row_) && chance() &&
          !bytes.empty()) {
        ++lost_in_a_row_;
        const auto bit = std::uniform_int_distribution<std::size_t>(0, len * 8 - 1)(rng_);
        bytes[bit / 8] = static_cast<std::uint8_t>(bytes[bit / 8] ^ (1U << (bit % 8)));
        ++injected_;
        to_car(bytes.data(), len, false, now);
      } else {
        to_car(data, len, true, now);
      }
      break;
    case Fault::duplicate:
      to_car(data, len, true, now);
      if (chance()) {
        ++injected_;
        to_car(data, len, false, now);
      }
      break;
    case Fault::reorder:
      if (!held_.empty()) {
        to_car(data, len, true, now);
        ++injected_;  // the held one now arrives behind a newer one
        to_car(held_.data(), held_.size(), false, now);
        held_.clear();
      } else if (chance()) {
        held_ = bytes;
      } else {
        to_car(data, len, true, now);
      }
      break;
    case Fault::delay:
      delayed_.push_back({now + std::int64_t{delay_ms_} * 1'000'000, bytes});
      break;
    case Fault::insert: {
      to_car(data, len, true, now);
      if (chance()) {
        const std::size_t n = std::uniform_int_distribution<std::size_t>(0, 2)(rng_) == 0
                                  ? kDatagramBytes
                                  : std::uniform_int_distribution<std::size_t>(1, 300)(rng_);
        std::vector<std::uint8_t> junk(n);
        for (auto& b : junk) b = static_cast<std::uint8_t>(rng_());
        ++injected_;
        to_car(junk.data(), junk.size(), false, now);
      }
      break;
    }
    case Fault::masquerade:
      to_car(data, len, true, now);
      if (chance()) {
        ++injected_;
        if (!last_status_.empty() && (rng_() & 1U) != 0) {
          to_car(last_status_.data(), last_status_.size(), false, now);
        } else {
          LinkKey impostor = key_;
          impostor.bytes[0] ^= 0x5A;
          BaseLink fake(impostor, car_id_, 0xBAD);
          std::array<std::uint8_t, kDatagramBytes> b{};
          for (std::uint64_t i = 0; i <= impostor_seq_; ++i) fake.heartbeat(now, flags::go, b);
          ++impostor_seq_;
          to_car(b.data(), b.size(), false, now);
        }
      }
      break;
    case Fault::wrong_car:
      to_car(data, len, true, now);
      if (chance()) {
        BaseLink other(key_, car_id_ + 1, 0x0C0C);
        std::array<std::uint8_t, kDatagramBytes> b{};
        other.stop(now, b);
        ++injected_;
        to_car(b.data(), b.size(), false, now);
      }
      break;
    case Fault::replay:
      to_car(data, len, true, now);
      if (captured_.size() >= 20 && chance()) {
        const auto i = std::uniform_int_distribution<std::size_t>(0, captured_.size() - 20)(rng_);
        ++injected_;
        to_car(captured_[i].data(), captured_[i].size(), false, now);
      }
      break;
  }
  captured_.push_back(std::move(bytes));
  if (captured_.size() > 200) captured_.pop_front();
}

void UdpProxy::run() {
  std::array<std::uint8_t, 2048> buf{};
  while (!stop_) {
    pollfd fds[2] = {{front_.fd(), POLLIN, 0}, {back_.fd(), POLLIN, 0}};
    (void)::poll(fds, 2, 1);
    const std::int64_t now = rt::monotonic_now_ns();
    UdpPeer from;
    std::size_t len = 0;
    while (front_.try_receive(buf, from, len)) {
      base_ = from;
      from_base(buf.data(), std::min(len, buf.size()), now);
    }
    while (back_.try_receive(buf, from, len)) {
      std::lock_guard lock(mutex_);
      last_status_.assign(buf.begin(), buf.begin() + static_cast<long>(std::min(len, buf.size())));
      (void)front_.send_to(base_, std::span(buf.data(), std::min(len, buf.size())));
    }
    std::lock_guard lock(mutex_);
    while (!delayed_.empty() && delayed_.front().due_ns <= now) {
      to_car(delayed_.front().bytes.data(), delayed_.front().bytes.size(), false, now);
      delayed_.pop_front();
    }
  }
}

}  // namespace fsae::safety::test
