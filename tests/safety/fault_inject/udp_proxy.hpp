#pragma once
// A seeded userspace UDP proxy between the base station and the watchdog that injects the
// IEC 61784-3 link errors (research/safety-supervisors.md §3.3) plus replay of captured valid
// datagrams. netem needs CAP_NET_ADMIN; this runs anywhere and is reproducible from its seed.
// Base -> car datagrams pass through the fault; car -> base replies pass untouched.

#include <array>
#include <atomic>
#include <cstdint>
#include <deque>
#include <mutex>
#include <random>
#include <thread>
#include <vector>

#include "safety/heartbeat_wire.hpp"
#include "safety/link/udp_socket.hpp"

namespace fsae::safety::test {

enum class Fault : int {
  none,
  drop_all,     // loss (total): the heartbeat timeout must trip
  random_loss,  // loss (random, probability p): must not trip while bursts stay short
  corrupt,      // corruption: one random bit flipped
  duplicate,    // unintended repetition: a datagram sent twice
  reorder,      // incorrect sequence: a datagram held back behind the next one
  delay,        // unacceptable delay: every datagram held delay_ms
  insert,       // insertion: random datagrams of random length added to the stream
  masquerade,   // masquerade: an impostor with another key, and our own status reflected back
  wrong_car,    // addressing: a base station of another car (same key: the worst case)
  replay,       // replay of a captured valid datagram from earlier in the session
};
[[nodiscard]] const char* to_string(Fault f) noexcept;

class UdpProxy {
 public:
  UdpProxy(const UdpPeer& watchdog, std::uint64_t seed, const LinkKey& key, std::uint32_t car_id);
  ~UdpProxy();

  void set_fault(Fault f, double probability = 1.0, int delay_ms = 0);
  [[nodiscard]] int front_port() const noexcept { return front_.port(); }
  // Datagrams added or altered by the fault since the last set_fault (each must be dropped).
  [[nodiscard]] std::uint64_t injected() const noexcept { return injected_.load(); }
  // Genuine base datagrams forwarded unaltered since the last set_fault.
  [[nodiscard]] std::uint64_t genuine() const noexcept { return genuine_.load(); }
  // The last genuine base datagram forwarded unaltered to the watchdog entered its socket
  // between these two CLOCK_MONOTONIC times (just before sendto, just after it returned).
  [[nodiscard]] std::int64_t last_forward_ns() const noexcept { return last_forward_ns_.load(); }
  [[nodiscard]] std::int64_t last_forward_done_ns() const noexcept {
    return last_forward_done_ns_.load();
  }
  // Faults that destroy genuine heartbeats (corruption) destroy at most this many in a row:
  // two leave a 150 ms gap, under the 200 ms timeout, so the row tests the drop and not a
  // heartbeat loss. Uncapped, 30 % corruption at 20 Hz loses 3 or more in a row every few
  // seconds, which trips the car (rightly) and makes the next heartbeat stale.
  static constexpr int kDefaultMaxLostInARow = 2;
  void set_max_lost_in_a_row(int n) noexcept { max_lost_in_a_row_ = n; }

 private:
  void run();
  void from_base(const std::uint8_t* data, std::size_t len, std::int64_t now);
  void to_car(const std::uint8_t* data, std::size_t len, bool genuine, std::int64_t now);
  bool chance();

  UdpSocket front_{"127.0.0.1", 0};  // the base station sends here
  UdpSocket back_{"127.0.0.1", 0};   // we talk to the watchdog from here
  UdpPeer watchdog_;
  UdpPeer base_;
  std::mt19937_64 rng_;
  LinkKey key_;
  std::uint32_t car_id_;
  std::mutex mutex_;  // guards the fault settings (the proxy is a test tool, not RT code)
  Fault fault_ = Fault::none;
  double probability_ = 1.0;
  int delay_ms_ = 0;
  std::atomic<std::uint64_t> injected_{0};
  std::atomic<std::uint64_t> genuine_{0};
  std::atomic<std::int64_t> last_forward_ns_{0};
  std::atomic<std::int64_t> last_forward_done_ns_{0};
  std::atomic<int> max_lost_in_a_row_{kDefaultMaxLostInARow};  // negative: no cap
  int lost_in_a_row_ = 0;
  std::vector<std::uint8_t> held_;
  struct Delayed {
    std::int64_t due_ns;
    std::vector<std::uint8_t> bytes;
  };
  std::deque<Delayed> delayed_;
  std::deque<std::vector<std::uint8_t>> captured_;
  std::vector<std::uint8_t> last_status_;
  std::uint64_t impostor_seq_ = 0;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace fsae::safety::test
