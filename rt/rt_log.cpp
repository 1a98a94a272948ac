#include "rt/rt_log.hpp"

#include <fmt/args.h>
#include <fmt/format.h>

#include "rt/rt_log_drain.hpp"

namespace fsae::rt {

std::string format_rt_log_message(const RtLogRecord& record) {
  if (record.format == nullptr) return "(RT log record without a format)";
  fmt::dynamic_format_arg_store<fmt::format_context> store;
  const std::size_t n = std::min<std::size_t>(record.arg_count, kRtLogMaxArgs);
  for (std::size_t i = 0; i < n; ++i) {
    const RtLogArg& a = record.args[i];
    switch (a.kind) {
      case RtLogArg::Kind::signed_int:
        store.push_back(a.value.i);
        break;
      case RtLogArg::Kind::unsigned_int:
        store.push_back(a.value.u);
        break;
      case RtLogArg::Kind::real:
        store.push_back(a.value.d);
        break;
      case RtLogArg::Kind::named:
        store.push_back(a.name != nullptr ? a.name(a.value.u) : std::to_string(a.value.u));
        break;
      case RtLogArg::Kind::none:
        store.push_back("?");
        break;
    }
  }
  try {
    return fmt::vformat(record.format, store);
  } catch (const fmt::format_error& e) {
    return std::string("(bad RT log format \"") + record.format + "\": " + e.what() + ")";
  }
}

namespace {
spdlog::level::level_enum to_spdlog(LogLevel level) {
  switch (level) {
    case LogLevel::trace:
      return spdlog::level::trace;
    case LogLevel::debug:
      return spdlog::level::debug;
    case LogLevel::info:
      return spdlog::level::info;
    case LogLevel::warn:
      return spdlog::level::warn;
    case LogLevel::error:
      return spdlog::level::err;
  }
  return spdlog::level::info;
}
}  // namespace

RtLogDrain::RtLogDrain(RtLog& log, std::shared_ptr<spdlog::logger> logger,
                       std::chrono::milliseconds poll_period)
    : log_(log), logger_(std::move(logger)), poll_period_(poll_period) {
  thread_ = std::thread([this] {
    while (!stop_.load(std::memory_order_acquire)) {
      drain_once();
      std::this_thread::sleep_for(poll_period_);
    }
    drain_once();
  });
}

RtLogDrain::~RtLogDrain() {
  stop();
}

void RtLogDrain::stop() {
  stop_.store(true, std::memory_order_release);
  if (thread_.joinable()) thread_.join();
}

std::size_t RtLogDrain::drain_once() {
  std::size_t n = 0;
  RtLogRecord record;
  while (log_.try_pop(record)) {
    // The record's CLOCK_MONOTONIC stamp goes in the text: spdlog's own time is when we drained.
    logger_->log(to_spdlog(record.level), "[t={:.6f}s] {}",
                 static_cast<double>(record.time_ns) / 1e9, format_rt_log_message(record));
    ++n;
  }
  report_new_drops();
  return n;
}

void RtLogDrain::report_new_drops() {
  const std::uint64_t drops = log_.drops();
  if (drops != reported_drops_) {
    logger_->warn("RT log ring full: {} records dropped (total {})", drops - reported_drops_,
                  drops);
    reported_drops_ = drops;
  }
}

}  // namespace fsae::rt
