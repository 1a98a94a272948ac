#pragma once
// Brings an MTi from power-up or measurement into the configured output and back to
// measurement (protocols.md §2.7). Pure and time-passed-in: the reader thread writes what
// poll() returns, feeds every XsensReply to on_reply(), and reads done()/failed()/error().
// Not real-time: error() text is built with std::string when a step fails.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "drivers/xsens/xbus.hpp"
#include "drivers/xsens/xsens_commands.hpp"
#include "drivers/xsens/xsens_messages.hpp"

namespace fsae::drivers::xsens {

enum class XsensMode : std::uint8_t { legacy, mtdata2 };

// What the device should send once configured.
struct XsensDeviceSetup {
  XsensMode mode = XsensMode::legacy;
  LegacyOutputConfig legacy;                         // legacy: SetOutputMode, SetOutputSettings
  std::uint16_t legacy_period_ticks = 1152;          // legacy: SetPeriod, 1/115200 s (100 Hz)
  std::array<OutputRequest, kMaxOutputs> outputs{};  // mtdata2: SetOutputConfiguration
  std::size_t output_count = 0;
};

struct ConfiguratorTiming {
  std::int64_t reply_timeout_ns = 500'000'000;
  int attempts = 2;     // sends per step before giving up
  int max_wakeups = 3;  // WakeUps tolerated in one run (each restarts the sequence)
};

enum class ConfigStep : std::uint8_t {
  go_to_config,
  req_did,
  set_output_mode,
  set_output_settings,
  set_period,
  set_output_configuration,
  go_to_measurement,
};
[[nodiscard]] const char* step_name(ConfigStep step) noexcept;  // the device message's name

class XsensConfigurator {
 public:
  enum class State : std::uint8_t { idle, running, done, failed };

  // device_name starts every error() message, so the operator knows which device failed.
  XsensConfigurator(const XsensDeviceSetup& setup, const ConfiguratorTiming& timing,
                    std::string device_name = "xsens");

  // (Re)starts the sequence at GoToConfig; the first poll() returns its frame.
  void start(std::int64_t now_ns);

  // The frame to write now: a WakeUpAck, a step's first send or its retry; nullopt if nothing
  // is due. Also detects timeouts (a reply is late once now - sent >= reply_timeout_ns).
  // Call it until it returns nullopt.
  [[nodiscard]] std::optional<TxFrame> poll(std::int64_t now_ns);

  // Every non-data message the parser emits. Data frames need not be passed.
  void on_reply(const XsensReply& reply, std::int64_t now_ns);

  [[nodiscard]] State state() const noexcept { return state_; }
  [[nodiscard]] bool done() const noexcept { return state_ == State::done; }
  [[nodiscard]] bool failed() const noexcept { return state_ == State::failed; }
  // "xsens: no reply to SetOutputSettings within 0.5 s (2 attempts)"; empty unless failed.
  [[nodiscard]] const std::string& error() const noexcept { return error_; }
  [[nodiscard]] std::optional<ConfigStep> current_step() const noexcept;
  // When poll() must next be called for a timeout, if a reply is awaited.
  [[nodiscard]] std::optional<std::int64_t> deadline_ns() const noexcept;
  [[nodiscard]] std::optional<std::uint32_t> device_id() const noexcept { return device_id_; }

  [[nodiscard]] std::uint64_t retries() const noexcept { return retries_; }
  [[nodiscard]] std::uint64_t wakeups() const noexcept { return wakeups_; }
  [[nodiscard]] std::uint64_t ignored_replies() const noexcept { return ignored_; }

 private:
  [[nodiscard]] TxFrame frame_for(ConfigStep step) const;
  [[nodiscard]] bool check_reply(ConfigStep step, const XsensReply& reply);
  void fail(const std::string& message);
  void restart();

  XsensDeviceSetup setup_;
  ConfiguratorTiming timing_;
  std::array<ConfigStep, 7> steps_{};
  std::size_t step_count_ = 0;
  std::size_t step_index_ = 0;
  State state_ = State::idle;
  bool send_due_ = false;
  bool wakeup_ack_due_ = false;
  int attempts_sent_ = 0;
  int wakeups_this_run_ = 0;
  std::int64_t sent_at_ns_ = 0;
  std::optional<std::uint32_t> device_id_;
  std::uint64_t retries_ = 0;
  std::uint64_t wakeups_ = 0;
  std::uint64_t ignored_ = 0;
  std::string device_name_;
  std::string error_;
};

}  // namespace fsae::drivers::xsens
