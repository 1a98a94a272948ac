#pragma once
// Follows the watchdog's segment for the whole job: attaches at start-up, then a non-RT thread
// checks every poll period whether the name now holds a new segment (a restarted watchdog
// unlinks the old one and creates another: its inode changes) and attaches to it. The loop
// takes the current mapping with one atomic load (current_rt()), so the hand-over never blocks
// it; an old mapping is kept until exit, because the loop may still be using it for the cycle
// in progress. A new watchdog starts disarmed, so the car stays braked until it is armed again
// (the loop keeps gating on the new segment's status).
// (Tried before: the old control kept writing its heartbeat into the replaced segment.)

#include <sys/types.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "ipc/shm_segment.hpp"
#include "msg/safety_segment.hpp"

namespace fsae::car {

class SafetyWatch {
 public:
  using Log = std::function<void(const std::string&)>;

  SafetyWatch(std::string shm_name, std::chrono::milliseconds poll_period, Log log);
  ~SafetyWatch();
  SafetyWatch(const SafetyWatch&) = delete;
  SafetyWatch& operator=(const SafetyWatch&) = delete;

  // Blocking: waits up to `wait` for the watchdog's segment. "" or the error naming it (missing,
  // or of another layout version: both versions named by ipc).
  [[nodiscard]] std::string attach_first_blocking(std::chrono::milliseconds wait);
  // Starts the watcher thread.
  void start();
  void stop();

  // RT: the segment the loop writes and reads this cycle.
  [[nodiscard]] msg::SafetyShm* current_rt() const noexcept {
    return current_.load(std::memory_order_acquire);
  }
  [[nodiscard]] std::uint64_t attachments() const noexcept { return attachments_.load(); }

 private:
  bool try_attach(std::string& error);
  void watch();

  std::string name_;
  std::chrono::milliseconds poll_;
  Log log_;
  std::vector<ipc::ShmObject<msg::SafetyShm>> mappings_;  // the watcher's; kept until exit
  ino_t inode_ = 0;
  std::atomic<msg::SafetyShm*> current_{nullptr};
  std::atomic<std::uint64_t> attachments_{0};
  std::atomic<bool> stop_{false};
  std::mutex mutex_;
  std::condition_variable wake_;
  std::thread thread_;
};

}  // namespace fsae::car
