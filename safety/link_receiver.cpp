#include "safety/link_receiver.hpp"

namespace fsae::safety {

const char* to_string(RxResult result) noexcept {
  static constexpr const char* kNames[kRxResultCount] = {
      "heartbeat", "stop",       "truncated", "oversized", "bad_mac", "malformed",
      "wrong_car", "wrong_type", "replay",    "reorder",   "stale",   "unsynced"};
  const auto i = static_cast<std::size_t>(result);
  return i < static_cast<std::size_t>(kRxResultCount) ? kNames[i] : "unknown";
}

std::uint64_t LinkCounters::dropped() const noexcept {
  std::uint64_t n = 0;
  for (std::size_t i = static_cast<std::size_t>(RxResult::truncated); i < by_result.size(); ++i) {
    n += by_result[i];
  }
  return n;
}

std::uint16_t LinkReceiver::link_quality_permille() const noexcept {
  const std::uint64_t total = quality_ok_ + quality_lost_;
  if (total == 0) return 0;
  return static_cast<std::uint16_t>(quality_ok_ * 1000U / total);
}

RxResult LinkReceiver::count(RxResult r) noexcept {
  ++counters_.by_result[static_cast<std::size_t>(r)];
  return r;
}

bool LinkReceiver::retired(std::uint64_t session) const noexcept {
  // Unused slots hold 0, which decode() never lets through as a session id.
  for (const std::uint64_t s : retired_) {
    if (s == session) return true;
  }
  return false;
}

RxResult LinkReceiver::accept(std::span<const std::uint8_t> bytes, std::int64_t now_ns) noexcept {
  Datagram d;
  switch (decode(bytes, key_, d)) {
    case DecodeResult::ok:
      break;
    case DecodeResult::truncated:
      return count(RxResult::truncated);
    case DecodeResult::oversized:
      return count(RxResult::oversized);
    case DecodeResult::bad_mac:
      return count(RxResult::bad_mac);
    case DecodeResult::malformed:
      return count(RxResult::malformed);
  }
  if (d.car_id != config_.car_id) return count(RxResult::wrong_car);
  if (d.type == MessageType::status) return count(RxResult::wrong_type);
  echo_ = EchoInfo{true, d.session_id, d.sequence, d.send_time_ns};
  if (have_session_ && d.session_id == session_) return count(check_sequence(d, now_ns));
  if (retired(d.session_id)) return count(RxResult::replay);
  if (d.type == MessageType::stop) return count(accept_stop(d, now_ns));
  if (d.peer_session != car_session_) return count(RxResult::unsynced);
  if (stale(d, now_ns)) return count(RxResult::stale);
  adopt(d, now_ns);
  return count(RxResult::heartbeat);
}

// A STOP from a session we have not adopted: honoured, but it changes nothing else.
RxResult LinkReceiver::accept_stop(const Datagram&, std::int64_t) noexcept {
  base_.stop = true;
  stop_since_step_ = true;
  return RxResult::stop;
}

RxResult LinkReceiver::check_sequence(const Datagram& d, std::int64_t now_ns) noexcept {
  if (d.sequence <= last_seq_) {
    const std::uint64_t back = last_seq_ - d.sequence;
    if (back >= kWindow) return RxResult::replay;
    return seen_.test(back) ? RxResult::replay : RxResult::reorder;
  }
  // A late STOP is still honoured: stopping is always safe.
  if (d.type == MessageType::heartbeat && stale(d, now_ns)) return RxResult::stale;
  const std::uint64_t ahead = d.sequence - last_seq_;
  seen_ <<= ahead;
  seen_.set(0);
  quality_lost_ += ahead - 1;
  last_seq_ = d.sequence;
  adopt(d, now_ns);
  return d.type == MessageType::stop ? RxResult::stop : RxResult::heartbeat;
}

bool LinkReceiver::stale(const Datagram& d, std::int64_t now_ns) const noexcept {
  // An echo from the future cannot be one of our times (it is authentic, so a base bug).
  return d.echo_send_time_ns > now_ns || now_ns - d.echo_send_time_ns > config_.max_age_ns;
}

void LinkReceiver::adopt(const Datagram& d, std::int64_t now_ns) noexcept {
  if (!have_session_ || d.session_id != session_) {
    // Before the first adoption session_ is 0, which matches no datagram: retiring it is
    // harmless, and it is the first slot to be reused.
    retired_[retired_next_] = session_;
    retired_next_ = (retired_next_ + 1) % kRetiredSessions;
    have_session_ = true;
    session_ = d.session_id;
    last_seq_ = d.sequence;
    seen_.reset();
    seen_.set(0);
    quality_ok_ = 0;
    quality_lost_ = 0;
  }
  ++quality_ok_;
  base_rtt_ns_ = d.base_rtt_ns;
  if (quality_ok_ + quality_lost_ > kQualityWindow) {
    quality_ok_ /= 2;
    quality_lost_ /= 2;
  }
  if (d.type == MessageType::stop) {
    base_.stop = true;
    stop_since_step_ = true;
    return;
  }
  base_.stop = false;
  base_.heartbeat_seen = true;
  base_.last_heartbeat_ns = now_ns;
  base_.go = (d.flags & flags::go) != 0;
  base_.arm_enable = (d.flags & flags::arm_enable) != 0;
  base_.reset = (d.flags & flags::reset) != 0;
  base_.requested_mode =
      (d.flags & flags::human_on_board) != 0 ? Mode::human_on_board : Mode::driverless;
}

}  // namespace fsae::safety
