#pragma once
// The senders of the heartbeat link and the base station's status receiver. Pure: time and
// session ids are arguments (the caller draws the session id from the kernel at boot).
//
// BaseLink (base station): heartbeats and STOPs with a strictly increasing sequence, echoing
// the car session and the send time of the newest authentic status reply (the car's freshness
// bound, link_receiver.hpp); it adopts a car session only from a status that echoes its own
// session, so a recorded status cannot redirect it.
// CarStatusSender (watchdog): status replies echoing the base datagram they answer, so the
// base computes the round-trip time on its own clock.

#include <cstdint>
#include <span>

#include "safety/heartbeat_wire.hpp"

namespace fsae::safety {

struct CarStatus {
  bool received = false;
  Datagram last;  // the newest accepted status
  std::int64_t received_ns = 0;
  std::int64_t rtt_ns = -1;  // now - echoed send time, when the echo is ours
};

enum class StatusResult : std::uint8_t {
  accepted = 0,
  dropped_decode = 1,      // truncated, oversized, bad MAC, malformed
  dropped_addressing = 2,  // wrong car or not a status
  dropped_foreign = 3,     // echoes another base session
  dropped_old = 4,         // not newer than the last status of that car session
};

class BaseLink {
 public:
  BaseLink(const LinkKey& key, std::uint32_t car_id, std::uint64_t session) noexcept
      : key_(key), car_id_(car_id), session_(session) {}

  void heartbeat(std::int64_t now_ns, std::uint16_t flag_bits,
                 std::span<std::uint8_t, kDatagramBytes> out) noexcept;
  void stop(std::int64_t now_ns, std::span<std::uint8_t, kDatagramBytes> out) noexcept;

  StatusResult accept_status(std::span<const std::uint8_t> bytes, std::int64_t now_ns) noexcept;

  [[nodiscard]] const CarStatus& car() const noexcept { return car_; }
  [[nodiscard]] std::uint64_t session() const noexcept { return session_; }
  [[nodiscard]] std::uint64_t sequence() const noexcept { return sequence_; }
  [[nodiscard]] std::uint64_t dropped() const noexcept { return dropped_; }

 private:
  void make(MessageType type, std::int64_t now_ns, std::uint16_t flag_bits,
            std::span<std::uint8_t, kDatagramBytes> out) noexcept;

  LinkKey key_;
  std::uint32_t car_id_;
  std::uint64_t session_;
  std::uint64_t sequence_ = 0;
  std::uint64_t car_session_ = 0;
  std::uint64_t car_sequence_ = 0;
  std::int64_t car_send_time_ns_ = 0;
  std::uint64_t dropped_ = 0;
  CarStatus car_;
};

class CarStatusSender {
 public:
  CarStatusSender(const LinkKey& key, std::uint32_t car_id, std::uint64_t session) noexcept
      : key_(key), car_id_(car_id), session_(session) {}

  // echo_session/sequence/send_time: the base datagram this answers.
  void make(std::int64_t now_ns, std::uint64_t echo_session, std::uint64_t echo_sequence,
            std::int64_t echo_send_time_ns, const StatusBody& body,
            std::span<std::uint8_t, kDatagramBytes> out) noexcept;

 private:
  LinkKey key_;
  std::uint32_t car_id_;
  std::uint64_t session_;
  std::uint64_t sequence_ = 0;
};

}  // namespace fsae::safety
