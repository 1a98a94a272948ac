#pragma once
// A base station and a car end of the heartbeat link, wired together in memory.
#include <sodium.h>

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "safety/heartbeat_wire.hpp"
#include "safety/link_peers.hpp"
#include "safety/link_receiver.hpp"

namespace fsae::safety::test {

inline constexpr std::int64_t kLinkMs = 1'000'000;
inline constexpr std::uint32_t kCarId = 7;
inline constexpr std::uint64_t kCarSession = 0xC0FFEE0000000001ULL;
inline constexpr std::uint64_t kBaseSession = 0xBA5E000000000001ULL;
inline constexpr std::int64_t kMaxAge = 100 * kLinkMs;

using Bytes = std::array<std::uint8_t, kDatagramBytes>;

inline LinkKey test_key(std::uint8_t seed = 1) {
  LinkKey k;
  for (std::size_t i = 0; i < k.bytes.size(); ++i) {
    k.bytes[i] = static_cast<std::uint8_t>(seed * 31 + i);
  }
  return k;
}

// Recomputes the MAC after a test edited the body: an authentic but malformed datagram.
inline void reseal(Bytes& b, const LinkKey& key) {
  crypto_auth(b.data() + kBodyBytes, b.data(), kBodyBytes, key.bytes.data());
}

inline LinkReceiverConfig receiver_config() {
  return LinkReceiverConfig{kCarId, kMaxAge};
}

struct LinkRig {
  LinkKey key = test_key();
  LinkReceiver car{key, receiver_config(), kCarSession};
  BaseLink base{key, kCarId, kBaseSession};
  CarStatusSender status{key, kCarId, kCarSession};
  std::int64_t base_clock_ns = 5'000 * kLinkMs;  // the two machines' clocks differ
  std::int64_t car_clock_ns = 90'000 * kLinkMs;

  LinkRig() { (void)crypto_init(); }

  Bytes heartbeat(std::uint16_t f = 0) {
    Bytes b{};
    base.heartbeat(base_clock_ns, f, b);
    return b;
  }
  Bytes stop() {
    Bytes b{};
    base.stop(base_clock_ns, b);
    return b;
  }
  RxResult deliver(const Bytes& b) { return car.accept(b, car_clock_ns); }
  void advance(std::int64_t dt) {
    base_clock_ns += dt;
    car_clock_ns += dt;
  }
  // The car answers the newest base datagram; the base learns the car session from it.
  StatusResult reply(StatusBody body = {}) {
    Bytes b{};
    const EchoInfo& e = car.echo();
    status.make(car_clock_ns, e.session, e.sequence, e.send_time_ns, body, b);
    return base.accept_status(b, base_clock_ns);
  }
  // Unsynced first heartbeat, a status reply, then heartbeats are adopted.
  void sync() {
    (void)deliver(heartbeat());
    (void)reply();
  }
};

}  // namespace fsae::safety::test
