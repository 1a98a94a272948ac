#pragma once
// One cycle of fsae-watchdog: read every input (base-station datagrams, the control heartbeat,
// the panel switches), step the pure supervisor, drive the safety lines, publish the status.
// Construction is start-up (requests GPIO lines, may throw); cycle() is allocation-free and
// makes only non-sleeping syscalls (recvfrom/sendto MSG_DONTWAIT, kill, pread, GPIO ioctls on
// SoC lines), so it runs in the RT loop.

#include <sys/types.h>

#include <array>
#include <cstdint>

#include "drivers/gpio/gpio.hpp"
#include "drivers/gpio/gpio_params.hpp"
#include "msg/safety_segment.hpp"
#include "rt/rt_log.hpp"
#include "safety/link/udp_socket.hpp"
#include "safety/link_peers.hpp"
#include "safety/link_receiver.hpp"
#include "safety/supervisor.hpp"
#include "safety/watchdog/process_probe.hpp"
#include "safety/watchdog/watchdog_params.hpp"

namespace fsae::safety {

struct WatchdogCounters {
  std::uint64_t cycles = 0;
  std::uint64_t replies_sent = 0;
  std::uint64_t reply_failures = 0;
  std::uint64_t gpio_failures = 0;  // set/get refused or read back wrong
  std::uint64_t heartbeat_load_failures = 0;
};

class Watchdog {
 public:
  // Throws drivers::gpio::GpioError naming a line that is missing from [drivers.gpio].
  Watchdog(const SupervisorConfig& supervisor, const WatchdogParams& params,
           const drivers::gpio::GpioParams& gpio, const LinkKey& key, std::uint64_t car_session,
           UdpSocket& socket, drivers::gpio::GpioChip& chip, msg::SafetyShm& shm,
           rt::RtLog* log = nullptr);

  // Takes the datagrams waiting now (between cycles), stamped with their arrival time
  // `now_ns`: the heartbeat timeout runs from the arrival, not from the next cycle, which
  // would add up to a period to every trip (issue 5: trip before timeout + 2 periods).
  // Reads at most max_datagrams_per_cycle per cycle interval all calls together, and uses up
  // at least one of them per call, so a flood or a socket that keeps polling readable cannot
  // keep the loop from its next release. Allocation-free, non-blocking.
  void receive(std::int64_t now_ns) noexcept;
  [[nodiscard]] bool receive_budget_left() const noexcept { return receive_budget_ > 0; }

  // One supervisor step at `now_ns` (the cycle's wake-up); reads what receive() left.
  void cycle(std::int64_t now_ns) noexcept;

  // Relay open, brake applied: for a clean exit (the hardware watchdog covers an unclean one).
  void make_safe() noexcept;

  [[nodiscard]] const Supervisor& supervisor() const noexcept { return supervisor_; }
  [[nodiscard]] const LinkReceiver& link() const noexcept { return receiver_; }
  [[nodiscard]] const WatchdogCounters& counters() const noexcept { return counters_; }
  [[nodiscard]] ControlProcess control_process() const noexcept { return process_; }

 private:
  void read_link(std::int64_t now_ns) noexcept;
  ControlInputs read_control() noexcept;
  PanelInputs read_panel() noexcept;
  ReadbackInputs read_readback() noexcept;
  bool read_line(drivers::gpio::LineHandle h, bool fallback) noexcept;
  void write_outputs(const SupervisorOutputs& out) noexcept;
  void publish(std::int64_t now_ns, const SupervisorOutputs& out) noexcept;
  void reply(std::int64_t now_ns) noexcept;
  [[nodiscard]] StatusBody status_body() const noexcept;

  Supervisor supervisor_;
  LinkReceiver receiver_;
  CarStatusSender status_sender_;
  UdpSocket& socket_;
  drivers::gpio::GpioChip& chip_;
  msg::SafetyShm& shm_;
  rt::RtLog* log_;
  ProcessProbe probe_;
  int max_datagrams_;
  int receive_budget_;  // datagrams that may still be read before the next cycle ends
  Mode default_mode_;
  pid_t self_pid_;
  drivers::gpio::LineHandle relay_, brake_, alarm_, alive_, arm_, throttle_, estop_;
  bool sense_wired_ = false;
  drivers::gpio::LineHandle power_sense_{}, brake_sense_{};
  ReadbackInputs readback_;
  bool alive_level_ = false;
  bool self_check_ok_ = true;
  bool have_heartbeat_ = false;
  msg::ControlHeartbeat heartbeat_{};
  ControlProcess process_ = ControlProcess::unknown;
  UdpPeer reply_to_;
  bool reply_due_ = false;
  State last_state_ = State::off;
  SupervisorOutputs last_out_;
  WatchdogCounters counters_;
  std::array<std::uint8_t, kDatagramBytes + 1> rx_buf_{};
  std::array<std::uint8_t, kDatagramBytes> tx_buf_{};
};

}  // namespace fsae::safety
