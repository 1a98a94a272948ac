#pragma once
// The normal-priority side of RtLog: a thread that wakes every poll period, pops all records and
// writes them through an spdlog logger. Never run this at RT priority.

#include <spdlog/logger.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <thread>

#include "rt/rt_log.hpp"

namespace fsae::rt {

class RtLogDrain {
 public:
  RtLogDrain(RtLog& log, std::shared_ptr<spdlog::logger> logger,
             std::chrono::milliseconds poll_period = std::chrono::milliseconds(20));
  RtLogDrain(const RtLogDrain&) = delete;
  RtLogDrain& operator=(const RtLogDrain&) = delete;
  ~RtLogDrain();  // drains what is left, then joins

  // Stops the thread after a last drain; every record pushed before the call is written.
  void stop();

 private:
  // Pops and writes every record now in the ring. Only the drain thread calls it: the ring has
  // one consumer.
  std::size_t drain_once();
  void report_new_drops();

  RtLog& log_;
  std::shared_ptr<spdlog::logger> logger_;
  std::chrono::milliseconds poll_period_;
  std::atomic<bool> stop_{false};
  std::uint64_t reported_drops_ = 0;
  std::thread thread_;
};

}  // namespace fsae::rt
