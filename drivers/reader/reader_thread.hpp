#pragma once
// A device thread: SCHED_FIFO below the loop (reader_params.hpp), it first runs the device's
// start-up (MTK rate, Xsens configuration, IBEO start) and then its DeviceReader until asked to
// stop. A start-up that fails ends the thread with the device-named error, which the owner
// reads with wait_started_blocking() and refuses to run the car on.

#include <atomic>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <optional>
#include <string>

#include "rt/rt_thread.hpp"

namespace fsae::drivers {

class ReaderThread {
 public:
  // Returns "" when the device is ready, or the error naming it.
  using StartUp = std::function<std::string()>;
  // Runs the reader until the flag is raised: e.g. [&](auto& stop) { reader.run_blocking(stop); }
  using Run = std::function<void(const std::atomic<bool>& stop_requested)>;

  ReaderThread(std::string name, const rt::RtThreadConfig& config, std::size_t stack_bytes,
               StartUp start_up, Run run);
  ReaderThread(const ReaderThread&) = delete;
  ReaderThread& operator=(const ReaderThread&) = delete;
  ~ReaderThread();  // requests a stop and joins

  // Waits up to timeout_ms for the start-up to finish. nullopt: still starting; "": streaming;
  // otherwise the start-up's error (or the RT set-up's, when require_rt is set).
  [[nodiscard]] std::optional<std::string> wait_started_blocking(int timeout_ms);

  // The thread's RT set-up steps (empty until the thread has run them).
  [[nodiscard]] rt::RtSetupReport setup_report();

  void request_stop() noexcept { stop_.store(true, std::memory_order_relaxed); }

 private:
  void body(const rt::RtSetupReport& report, bool require_rt);

  std::string name_;
  StartUp start_up_;
  Run run_;
  std::atomic<bool> stop_{false};
  std::mutex mutex_;
  std::condition_variable started_cv_;
  std::optional<std::string> start_result_;
  rt::RtSetupReport report_;
  rt::RtThread thread_;  // last: it starts running in the constructor, after all else exists
};

}  // namespace fsae::drivers
