#include "drivers/xsens/xsens_configurator.hpp"

#include <algorithm>
#include <cstdio>
#include <span>
#include <utility>

namespace fsae::drivers::xsens {
namespace {

std::uint8_t mid_of(ConfigStep step) noexcept {
  switch (step) {
    case ConfigStep::go_to_config:
      return mid::kGoToConfig;
    case ConfigStep::req_did:
      return mid::kReqDid;
    case ConfigStep::set_output_mode:
      return mid::kSetOutputMode;
    case ConfigStep::set_output_settings:
      return mid::kSetOutputSettings;
    case ConfigStep::set_period:
      return mid::kSetPeriod;
    case ConfigStep::set_output_configuration:
      return mid::kSetOutputConfiguration;
    case ConfigStep::go_to_measurement:
      return mid::kGoToMeasurement;
  }
  return mid::kGoToConfig;
}

// 0 and 0xFFFF both mean "with every packet" (protocols.md §2.2).
std::uint16_t normalise_rate(std::uint16_t rate_hz) noexcept {
  return rate_hz == 0 ? kEveryPacket : rate_hz;
}

std::string describe(const OutputRequest& r) {
  char text[48];
  if (normalise_rate(r.rate_hz) == kEveryPacket) {
    std::snprintf(text, sizeof text, "0x%04X every packet", r.data_id);
  } else {
    std::snprintf(text, sizeof text, "0x%04X at %u Hz", r.data_id, unsigned{r.rate_hz});
  }
  return text;
}

}  // namespace

const char* step_name(ConfigStep step) noexcept {
  return mid_name(mid_of(step));
}

XsensConfigurator::XsensConfigurator(const XsensDeviceSetup& setup,
                                     const ConfiguratorTiming& timing, std::string device_name)
    : setup_(setup), timing_(timing), device_name_(std::move(device_name)) {
  if (timing_.attempts < 1) timing_.attempts = 1;
  auto add = [this](ConfigStep s) { steps_[step_count_++] = s; };
  add(ConfigStep::go_to_config);
  add(ConfigStep::req_did);
  if (setup_.mode == XsensMode::legacy) {
    add(ConfigStep::set_output_mode);
    add(ConfigStep::set_output_settings);
    add(ConfigStep::set_period);
  } else {
    add(ConfigStep::set_output_configuration);
  }
  add(ConfigStep::go_to_measurement);
}

void XsensConfigurator::restart() {
  state_ = State::running;
  step_index_ = 0;
  attempts_sent_ = 0;
  send_due_ = true;
}

void XsensConfigurator::start(std::int64_t now_ns) {
  (void)now_ns;  // the first send is stamped by poll()
  error_.clear();
  device_id_.reset();
  wakeups_this_run_ = 0;
  wakeup_ack_due_ = false;
  restart();
}

std::optional<ConfigStep> XsensConfigurator::current_step() const noexcept {
  if (state_ != State::running) return std::nullopt;
  return steps_[step_index_];
}

std::optional<std::int64_t> XsensConfigurator::deadline_ns() const noexcept {
  if (state_ != State::running || send_due_ || wakeup_ack_due_) return std::nullopt;
  return sent_at_ns_ + timing_.reply_timeout_ns;
}

TxFrame XsensConfigurator::frame_for(ConfigStep step) const {
  switch (step) {
    case ConfigStep::go_to_config:
      return make_go_to_config();
    case ConfigStep::req_did:
      return make_req_did();
    case ConfigStep::set_output_mode:
      return make_set_output_mode(setup_.legacy.output_mode);
    case ConfigStep::set_output_settings:
      return make_set_output_settings(setup_.legacy.output_settings);
    case ConfigStep::set_period:
      return make_set_period(setup_.legacy_period_ticks);
    case ConfigStep::set_output_configuration:
      return make_set_output_configuration(
          std::span<const OutputRequest>(setup_.outputs.data(), setup_.output_count));
    case ConfigStep::go_to_measurement:
      return make_go_to_measurement();
  }
  return make_go_to_config();
}

void XsensConfigurator::fail(const std::string& message) {
  state_ = State::failed;
  error_ = device_name_ + ": " + message;
}

std::optional<TxFrame> XsensConfigurator::poll(std::int64_t now_ns) {
  if (wakeup_ack_due_) {
    wakeup_ack_due_ = false;
    return make_wake_up_ack();
  }
  if (state_ != State::running) return std::nullopt;
  const ConfigStep step = steps_[step_index_];
  if (!send_due_) {
    if (now_ns - sent_at_ns_ < timing_.reply_timeout_ns) return std::nullopt;
    if (attempts_sent_ >= timing_.attempts) {
      char text[160];
      std::snprintf(text, sizeof text, "no reply to %s within %g s (%d attempt%s)", step_name(step),
                    static_cast<double>(timing_.reply_timeout_ns) * 1e-9, attempts_sent_,
                    attempts_sent_ == 1 ? "" : "s");
      fail(text);
      return std::nullopt;
    }
    ++retries_;
  }
  send_due_ = false;
  ++attempts_sent_;
  sent_at_ns_ = now_ns;
  return frame_for(step);
}

bool XsensConfigurator::check_reply(ConfigStep step, const XsensReply& reply) {
  const std::size_t n = std::min<std::size_t>(reply.payload_size, reply.payload.size());
  const std::uint8_t* p = reply.payload.data();
  if (step == ConfigStep::req_did) {
    if (n < 4) {
      fail("DeviceID reply to ReqDID carries " + std::to_string(n) + " bytes, expected at least 4");
      return false;
    }
    device_id_ = static_cast<std::uint32_t>(p[0]) << 24 | static_cast<std::uint32_t>(p[1]) << 16 |
                 static_cast<std::uint32_t>(p[2]) << 8 | p[3];
  }
  if (step == ConfigStep::set_output_configuration) {
    if (reply.truncated() || n != setup_.output_count * 4) {
      fail("SetOutputConfiguration echo has " + std::to_string(reply.payload_size / 4) +
           " entries, asked for " + std::to_string(setup_.output_count));
      return false;
    }
    for (std::size_t i = 0; i < setup_.output_count; ++i) {
      const OutputRequest got{static_cast<std::uint16_t>(p[4 * i] << 8 | p[4 * i + 1]),
                              static_cast<std::uint16_t>(p[4 * i + 2] << 8 | p[4 * i + 3])};
      const OutputRequest& asked = setup_.outputs[i];
      if (got.data_id != asked.data_id ||
          normalise_rate(got.rate_hz) != normalise_rate(asked.rate_hz)) {
        fail("SetOutputConfiguration echo differs at entry " + std::to_string(i) + ": asked " +
             describe(asked) + ", device set " + describe(got));
        return false;
      }
    }
  }
  return true;
}

void XsensConfigurator::on_reply(const XsensReply& reply, std::int64_t now_ns) {
  (void)now_ns;
  if (state_ == State::failed || state_ == State::idle) return;
  if (reply.mid == mid::kWakeUp) {
    // The device (re)booted: answering keeps it in config state, and whatever it had been
    // told is no longer known to hold, so the sequence restarts (protocols.md §2.2).
    ++wakeups_;
    wakeup_ack_due_ = true;
    if (state_ == State::done) wakeups_this_run_ = 0;  // a reboot while measuring: a new run
    if (++wakeups_this_run_ > timing_.max_wakeups) {
      fail("device sent WakeUp " + std::to_string(wakeups_this_run_) +
           " times during configuration (is it rebooting?)");
      return;
    }
    restart();
    return;
  }
  if (state_ != State::running || send_due_) {
    ++ignored_;
    return;
  }
  const ConfigStep step = steps_[step_index_];
  if (reply.mid == mid::kError) {
    const int code = reply.payload_size >= 1 ? reply.payload[0] : -1;
    std::string text =
        std::string(step_name(step)) + " refused: error " + std::to_string(code) + " (" +
        (code >= 0 ? error_code_text(static_cast<std::uint8_t>(code)) : "no error code") + ")";
    if (step == ConfigStep::set_output_configuration && code == 4) {
      text += "; a legacy (Mark III) device? set drivers.xsens.mode = \"legacy\"";
    }
    fail(text);
    return;
  }
  if (reply.mid != mid::ack(mid_of(step))) {
    ++ignored_;  // e.g. a late Ack to an earlier retry
    return;
  }
  if (!check_reply(step, reply)) return;
  ++step_index_;
  attempts_sent_ = 0;
  if (step_index_ == step_count_) {
    state_ = State::done;
    return;
  }
  send_due_ = true;
}

}  // namespace fsae::drivers::xsens
