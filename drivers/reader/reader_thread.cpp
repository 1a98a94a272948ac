#include "drivers/reader/reader_thread.hpp"

#include <chrono>

namespace fsae::drivers {

ReaderThread::ReaderThread(std::string name, const rt::RtThreadConfig& config,
                           std::size_t stack_bytes, StartUp start_up, Run run)
    : name_(std::move(name)),
      start_up_(std::move(start_up)),
      run_(std::move(run)),
      thread_(name_, config, stack_bytes,
              [this, require_rt = config.require_rt](const rt::RtSetupReport& report) {
                body(report, require_rt);
              }) {}

ReaderThread::~ReaderThread() {
  request_stop();
  thread_.join();
}

void ReaderThread::body(const rt::RtSetupReport& report, bool require_rt) {
  std::string error;
  if (require_rt && !report.all_ok())
    error = name_ + ": real-time set-up failed: " + report.failures();
  if (error.empty()) error = start_up_();
  {
    const std::lock_guard lock(mutex_);
    report_ = report;
    start_result_ = error;
  }
  started_cv_.notify_all();
  if (error.empty()) run_(stop_);
}

std::optional<std::string> ReaderThread::wait_started_blocking(int timeout_ms) {
  std::unique_lock lock(mutex_);
  started_cv_.wait_for(lock, std::chrono::milliseconds(timeout_ms),
                       [this] { return start_result_.has_value(); });
  return start_result_;
}

rt::RtSetupReport ReaderThread::setup_report() {
  const std::lock_guard lock(mutex_);
  return report_;
}

}  // namespace fsae::drivers
