#include "safety/link_peers.hpp"

namespace fsae::safety {

void BaseLink::make(MessageType type, std::int64_t now_ns, std::uint16_t flag_bits,
                    std::span<std::uint8_t, kDatagramBytes> out) noexcept {
  Datagram d;
  d.type = type;
  d.flags = flag_bits;
  d.car_id = car_id_;
  d.session_id = session_;
  d.sequence = ++sequence_;
  d.send_time_ns = now_ns;
  d.peer_session = car_session_;
  d.echo_sequence = car_sequence_;
  d.echo_send_time_ns = car_send_time_ns_;
  d.base_rtt_ns = car_.rtt_ns > 0 ? car_.rtt_ns : 0;
  encode(d, key_, out);
}

void BaseLink::heartbeat(std::int64_t now_ns, std::uint16_t flag_bits,
                         std::span<std::uint8_t, kDatagramBytes> out) noexcept {
  make(MessageType::heartbeat, now_ns, static_cast<std::uint16_t>(flag_bits & flags::all), out);
}

void BaseLink::stop(std::int64_t now_ns, std::span<std::uint8_t, kDatagramBytes> out) noexcept {
  make(MessageType::stop, now_ns, 0, out);
}

StatusResult BaseLink::accept_status(std::span<const std::uint8_t> bytes,
                                     std::int64_t now_ns) noexcept {
  Datagram d;
  StatusResult result = StatusResult::accepted;
  if (decode(bytes, key_, d) != DecodeResult::ok) {
    result = StatusResult::dropped_decode;
  } else if (d.car_id != car_id_ || d.type != MessageType::status) {
    result = StatusResult::dropped_addressing;
  } else if (d.peer_session != session_) {
    result = StatusResult::dropped_foreign;
  } else if (d.session_id == car_session_ && d.sequence <= car_sequence_) {
    result = StatusResult::dropped_old;
  }
  if (result != StatusResult::accepted) {
    ++dropped_;
    return result;
  }
  car_session_ = d.session_id;
  car_sequence_ = d.sequence;
  car_send_time_ns_ = d.send_time_ns;
  car_.received = true;
  car_.last = d;
  car_.received_ns = now_ns;
  car_.rtt_ns = now_ns - d.echo_send_time_ns;
  return result;
}

void CarStatusSender::make(std::int64_t now_ns, std::uint64_t echo_session,
                           std::uint64_t echo_sequence, std::int64_t echo_send_time_ns,
                           const StatusBody& body,
                           std::span<std::uint8_t, kDatagramBytes> out) noexcept {
  Datagram d;
  d.type = MessageType::status;
  d.car_id = car_id_;
  d.session_id = session_;
  d.sequence = ++sequence_;
  d.send_time_ns = now_ns;
  d.peer_session = echo_session;
  d.echo_sequence = echo_sequence;
  d.echo_send_time_ns = echo_send_time_ns;
  d.status = body;
  encode(d, key_, out);
}

}  // namespace fsae::safety
