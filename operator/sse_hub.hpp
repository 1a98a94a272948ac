#pragma once
// The live stream's fan-out: the publisher pushes each event to every client's bounded queue
// and never waits; a client whose queue is full has fallen behind (its socket is not draining)
// and is dropped, never buffered without bound. Each client's HTTP thread pops its own queue.
// Thread-safe.

#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace fsae::op {

class SseClient {
 public:
  explicit SseClient(std::size_t capacity) : capacity_(capacity) {}
  // Blocking up to timeout_ms: the next event, or false (timed out, dropped or closed: see
  // open()).
  [[nodiscard]] bool pop_blocking(std::string& out, int timeout_ms);
  [[nodiscard]] bool open() const;
  // Publisher side: false when the queue was full (the client is then dropped).
  [[nodiscard]] bool try_push(const std::string& event);
  void close();

 private:
  std::size_t capacity_;
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<std::string> queue_;
  bool open_ = true;
};

struct SseStats {
  std::size_t clients = 0;
  std::uint64_t dropped = 0;  // fell behind: queue full
  std::uint64_t events = 0;   // published
};

class SseHub {
 public:
  explicit SseHub(std::size_t queue_events) : queue_events_(queue_events) {}
  [[nodiscard]] std::shared_ptr<SseClient> add();
  void remove(const std::shared_ptr<SseClient>& c);
  void publish(const std::string& event);
  void close_all();
  [[nodiscard]] SseStats stats() const;
  [[nodiscard]] bool has_clients() const;

 private:
  std::size_t queue_events_;
  mutable std::mutex mutex_;
  std::vector<std::shared_ptr<SseClient>> clients_;
  SseStats stats_;
};

}  // namespace fsae::op
