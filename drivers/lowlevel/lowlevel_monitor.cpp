#include "drivers/lowlevel/lowlevel_monitor.hpp"

namespace fsae::drivers::lowlevel {

const char* to_string(EmergencyCause cause) noexcept {
  switch (cause) {
    case EmergencyCause::none:
      return "none";
    case EmergencyCause::ack_timeout:
      return "no ACK from the low-level controller within the timeout";
    case EmergencyCause::error_code:
      return "low-level controller reported an emergency error code";
    case EmergencyCause::unexpected_boot:
      return "low-level controller rebooted while the link was up";
    case EmergencyCause::status_emergency_brake:
      return "low-level controller status reports its emergency brake latched";
  }
  return "unknown cause";
}

bool demands_emergency(ErrorCode code) noexcept {
  switch (code) {
    case ErrorCode::emergency_brake_active:
    case ErrorCode::watchdog:
    case ErrorCode::steering_driver_fault:
    case ErrorCode::command_timeout:
    case ErrorCode::steering_sensor_range:
      return true;
    case ErrorCode::command_too_long:
    case ErrorCode::brake_servo_timeout:
      return false;
  }
  return true;  // a code outside the enum: default-deny
}

void LinkMonitor::request(EmergencyCause cause, ErrorCode code) noexcept {
  if (health_.emergency_requested) return;  // keep the first cause
  health_.emergency_requested = true;
  health_.cause = cause;
  health_.cause_code = code;
}

void LinkMonitor::on_ack(const Ack& /*ack*/, std::int64_t rx_time_ns) noexcept {
  seen_ack_ = true;
  last_ack_ns_ = rx_time_ns;
  ++health_.acks;
}

void LinkMonitor::on_error(const ErrorReport& report, std::int64_t /*rx_time_ns*/) noexcept {
  const auto index = static_cast<std::size_t>(report.code);
  if (index < health_.errors_by_code.size()) ++health_.errors_by_code[index];
  if (demands_emergency(report.code)) request(EmergencyCause::error_code, report.code);
}

void LinkMonitor::on_boot(std::int64_t /*rx_time_ns*/) noexcept {
  ++health_.boots;
  if (seen_ack_) request(EmergencyCause::unexpected_boot);
}

void LinkMonitor::on_status(const Status& status, std::int64_t /*rx_time_ns*/) noexcept {
  if ((status.present & field_emergency_brake) != 0 && status.emergency_brake) {
    request(EmergencyCause::status_emergency_brake);
  }
}

const LinkHealth& LinkMonitor::step(std::int64_t now_ns) noexcept {
  if (!seen_ack_) {
    health_.link_lost = true;
    health_.ack_age_ns = -1;
    return health_;
  }
  health_.ack_age_ns = now_ns - last_ack_ns_;
  health_.link_lost = health_.ack_age_ns > config_.ack_timeout_ns;
  if (health_.link_lost) request(EmergencyCause::ack_timeout);
  return health_;
}

void LinkMonitor::reset() noexcept {
  health_.emergency_requested = false;
  health_.cause = EmergencyCause::none;
  health_.cause_code = ErrorCode::command_too_long;
}

}  // namespace fsae::drivers::lowlevel
