#include "safety/watchdog/watchdog.hpp"

#include <unistd.h>

#include <algorithm>
#include <string>
#include <vector>

namespace fsae::safety {
namespace gpio = drivers::gpio;

static_assert(msg::WatchdogStatus::kLinkResults == static_cast<std::size_t>(kRxResultCount),
              "msg::WatchdogStatus::link_by_result has one slot per RxResult");

namespace {

// Namers for RtLog: called on the drain thread, so the RT cycle copies only the numbers.
std::string state_name(std::uint64_t v) {
  return to_string(static_cast<State>(v));
}
std::string reason_name(std::uint64_t v) {
  return to_string(static_cast<TripReason>(v));
}
std::string causes_name(std::uint64_t v) {
  return cause_names(static_cast<CauseSet>(v));
}

gpio::LineSpec find_line(const std::vector<gpio::LineSpec>& specs, const std::string& name,
                         gpio::Direction direction, const char* key) {
  const auto it = std::find_if(specs.begin(), specs.end(),
                               [&](const gpio::LineSpec& s) { return s.name == name; });
  if (it == specs.end()) {
    throw gpio::GpioError(std::string("watchdog.") + key + " = '" + name +
                          "': no such line in drivers.gpio.lines");
  }
  if (it->direction != direction) {
    throw gpio::GpioError(std::string("watchdog.") + key + " = '" + name + "': must be an " +
                          gpio::to_string(direction) + " in drivers.gpio.lines");
  }
  return *it;
}

gpio::LineHandle request(gpio::GpioChip& chip, const gpio::LineSpec& spec,
                         const std::string& consumer, bool initial_active) {
  gpio::LineRequest r = gpio::to_request(spec, consumer);
  r.initial_active = initial_active;
  return chip.request(r);
}

}  // namespace

Watchdog::Watchdog(const SupervisorConfig& supervisor, const WatchdogParams& params,
                   const gpio::GpioParams& gpio_params, const LinkKey& key,
                   std::uint64_t car_session, UdpSocket& socket, gpio::GpioChip& chip,
                   msg::SafetyShm& shm, rt::RtLog* log)
    : supervisor_(supervisor),
      receiver_(key,
                LinkReceiverConfig{static_cast<std::uint32_t>(params.car_id),
                                   static_cast<std::int64_t>(params.link_max_age_s * 1e9)},
                car_session),
      status_sender_(key, static_cast<std::uint32_t>(params.car_id), car_session),
      socket_(socket),
      chip_(chip),
      shm_(shm),
      log_(log),
      max_datagrams_(params.max_datagrams_per_cycle),
      receive_budget_(params.max_datagrams_per_cycle),
      default_mode_(params.default_mode == "human_on_board" ? Mode::human_on_board
                                                            : Mode::driverless),
      self_pid_(::getpid()) {
  using gpio::Direction;
  // Every name is checked before any line is requested, so a bad config claims nothing.
  const auto specs = gpio::parse_line_specs(gpio_params.lines);
  const auto out = [&](const std::string& name, const char* what) {
    return find_line(specs, name, Direction::output, what);
  };
  const auto in = [&](const std::string& name, const char* what) {
    return find_line(specs, name, Direction::input, what);
  };
  const gpio::LineSpec relay = out(params.trip_relay_line, "trip_relay_line");
  const gpio::LineSpec brake = out(params.brake_line, "brake_line");
  const gpio::LineSpec alarm = out(params.alarm_line, "alarm_line");
  const gpio::LineSpec alive = out(params.alive_line, "alive_line");
  const gpio::LineSpec arm = in(params.arm_line, "arm_line");
  const gpio::LineSpec throttle = in(params.throttle_line, "throttle_line");
  const gpio::LineSpec estop = in(params.estop_line, "estop_line");
  if (params.drive_power_sense_line.empty() != params.brake_sense_line.empty()) {
    throw gpio::GpioError(
        "watchdog.drive_power_sense_line and watchdog.brake_sense_line: give both sense lines "
        "or neither ('" +
        params.drive_power_sense_line + "', '" + params.brake_sense_line + "')");
  }
  sense_wired_ = !params.drive_power_sense_line.empty();
  gpio::LineSpec power_sense, brake_sense;
  if (sense_wired_) {
    power_sense = in(params.drive_power_sense_line, "drive_power_sense_line");
    brake_sense = in(params.brake_sense_line, "brake_sense_line");
  }
  const std::string& consumer = gpio_params.consumer;
  // Safe levels from the moment of the request: relay open, brake not released.
  relay_ = request(chip, relay, consumer, false);
  brake_ = request(chip, brake, consumer, false);
  alarm_ = request(chip, alarm, consumer, false);
  alive_ = request(chip, alive, consumer, false);
  arm_ = request(chip, arm, consumer, false);
  throttle_ = request(chip, throttle, consumer, false);
  estop_ = request(chip, estop, consumer, false);
  if (sense_wired_) {
    power_sense_ = request(chip, power_sense, consumer, false);
    brake_sense_ = request(chip, brake_sense, consumer, false);
  }
}

void Watchdog::receive(std::int64_t now_ns) noexcept {
  if (receive_budget_ <= 0) return;
  const int before = receive_budget_;
  read_link(now_ns);
  if (receive_budget_ == before) --receive_budget_;  // a wake-up that found nothing
}

void Watchdog::read_link(std::int64_t now_ns) noexcept {
  for (; receive_budget_ > 0; --receive_budget_) {
    UdpPeer from;
    std::size_t length = 0;
    if (!socket_.try_receive(rx_buf_, from, length)) break;
    const EchoInfo before = receiver_.echo();
    (void)receiver_.accept(std::span(rx_buf_.data(), std::min(length, rx_buf_.size())), now_ns);
    const EchoInfo& after = receiver_.echo();
    // Any authentic base datagram for this car, adopted or not, gets an answer: that is how
    // a new base session learns our session id and the time to echo.
    if (after.valid && (after.sequence != before.sequence || after.session != before.session)) {
      reply_to_ = from;
      reply_due_ = true;
    }
  }
}

ControlInputs Watchdog::read_control() noexcept {
  msg::ControlHeartbeat hb;
  if (shm_.control.try_load(hb)) {
    heartbeat_ = hb;
    have_heartbeat_ = true;
  } else if (have_heartbeat_) {
    // A writer preempted (or killed) mid-store: keep the last copy; if it never advances
    // again, the counter check trips.
    ++counters_.heartbeat_load_failures;
  }
  ControlInputs c;
  c.present = have_heartbeat_ && heartbeat_.version == msg::ControlHeartbeat::kVersion;
  process_ = c.present ? probe_.probe(heartbeat_.pid) : ControlProcess::unknown;
  c.process = process_;
  c.counter = heartbeat_.counter;
  c.emergency_code = heartbeat_.emergency_code;
  return c;
}

bool Watchdog::read_line(gpio::LineHandle h, bool fallback) noexcept {
  const auto v = chip_.get(h);
  if (!v) {
    ++counters_.gpio_failures;
    self_check_ok_ = false;
    return fallback;
  }
  return *v;
}

PanelInputs Watchdog::read_panel() noexcept {
  PanelInputs p;
  // An unreadable switch reads as the unsafe position: e-stop and throttle pressed.
  p.arm_button = read_line(arm_, false);
  p.throttle_pedal = read_line(throttle_, true);
  p.dash_estop = read_line(estop_, true);
  return p;
}

ReadbackInputs Watchdog::read_readback() noexcept {
  ReadbackInputs r;
  r.wired = sense_wired_;
  if (!sense_wired_) return r;
  // An unreadable sense line reads as the hardware doing the unsafe thing: power on, brake off.
  r.drive_power = read_line(power_sense_, true);
  r.brake_applied = read_line(brake_sense_, false);
  return r;
}

void Watchdog::write_outputs(const SupervisorOutputs& out) noexcept {
  alive_level_ = !alive_level_;
  const struct {
    gpio::LineHandle h;
    bool v;
  } lines[] = {{relay_, out.relay_closed},
               {brake_, !out.brake_applied},  // the release line: active = released
               {alarm_, out.alarm},
               {alive_, alive_level_}};
  for (const auto& l : lines) {
    const bool written = chip_.set(l.h, l.v);
    const auto back = chip_.get(l.h);
    if (!written || !back || *back != l.v) {
      ++counters_.gpio_failures;
      self_check_ok_ = false;
    }
  }
}

StatusBody Watchdog::status_body() const noexcept {
  const SupervisorState& s = supervisor_.state();
  StatusBody b;
  b.state = static_cast<std::uint8_t>(s.state);
  b.trip_reason = static_cast<std::uint8_t>(s.trip_reason);
  b.arm_step = static_cast<std::uint8_t>(s.arm_step);
  b.mode = static_cast<std::uint8_t>(s.mode);
  b.causes = s.causes;
  b.link_quality_permille = receiver_.link_quality_permille();
  b.control_emergency_code = s.control_emergency_code;
  b.dropped = receiver_.counters().dropped();
  b.readback_wired = readback_.wired;
  b.drive_power_sense = readback_.drive_power;
  b.brake_sense = readback_.brake_applied;
  return b;
}

void Watchdog::publish(std::int64_t now_ns, const SupervisorOutputs& out) noexcept {
  const SupervisorState& s = supervisor_.state();
  msg::WatchdogStatus st{};
  st.version = msg::WatchdogStatus::kVersion;
  st.watchdog_pid = self_pid_;
  st.stamp_ns = now_ns;
  st.cycles = counters_.cycles;
  st.state = static_cast<std::uint8_t>(s.state);
  st.trip_reason = static_cast<std::uint8_t>(s.trip_reason);
  st.arm_step = static_cast<std::uint8_t>(s.arm_step);
  st.mode = static_cast<std::uint8_t>(s.mode);
  st.causes = s.causes;
  st.relay_closed = out.relay_closed;
  st.brake_applied = out.brake_applied;
  st.alarm = out.alarm;
  st.driving_allowed = out.driving_allowed;
  st.last_arm_fault = static_cast<std::uint8_t>(s.last_arm_fault);
  st.control_process = static_cast<std::uint8_t>(process_);
  st.link_quality_permille = receiver_.link_quality_permille();
  st.link_rtt_ns = receiver_.base_rtt_ns();
  st.trips = s.trips;
  st.arm_aborts = s.arm_aborts;
  st.rejected_go = s.rejected_go;
  st.rejected_reset = s.rejected_reset;
  st.control_emergency_code = s.control_emergency_code;
  st.readback_wired = readback_.wired;
  st.drive_power_sense = readback_.drive_power;
  st.brake_sense = readback_.brake_applied;
  st.link_accepted =
      receiver_.counters().of(RxResult::heartbeat) + receiver_.counters().of(RxResult::stop);
  st.link_dropped = receiver_.counters().dropped();
  st.state_since_ns = s.state_since_ns;
  const BaseInputs base = receiver_.base_inputs();
  st.last_heartbeat_ns = base.heartbeat_seen ? base.last_heartbeat_ns : 0;
  const LinkCounters& lc = receiver_.counters();
  for (std::size_t i = 0; i < msg::WatchdogStatus::kLinkResults; ++i) {
    st.link_by_result[i] = lc.by_result[i];
  }
  shm_.watchdog.store(st);
}

void Watchdog::reply(std::int64_t now_ns) noexcept {
  if (!reply_due_) return;
  reply_due_ = false;
  const EchoInfo& e = receiver_.echo();
  status_sender_.make(now_ns, e.session, e.sequence, e.send_time_ns, status_body(), tx_buf_);
  if (socket_.send_to(reply_to_, tx_buf_)) {
    ++counters_.replies_sent;
  } else {
    ++counters_.reply_failures;
  }
}

void Watchdog::cycle(std::int64_t now_ns) noexcept {
  read_link(now_ns);
  SupervisorInputs in;
  in.now_ns = now_ns;
  in.base = receiver_.base_inputs();
  if (!in.base.heartbeat_seen) in.base.requested_mode = default_mode_;
  in.control = read_control();
  in.panel = read_panel();
  readback_ = read_readback();
  in.readback = readback_;
  in.self_check_ok = self_check_ok_;
  self_check_ok_ = true;  // re-earned every cycle by this cycle's reads and writes
  const SupervisorOutputs out = supervisor_.step(in);
  receiver_.consume_events();
  write_outputs(out);
  ++counters_.cycles;
  publish(now_ns, out);
  reply(now_ns);
  receive_budget_ = max_datagrams_;
  const SupervisorState& s = supervisor_.state();
  if (log_ != nullptr && s.state != last_state_) {
    // Into Emergency is a warning; every other change (arming, ready, driving, off) is news.
    const rt::LogLevel level =
        s.state == State::emergency ? rt::LogLevel::warn : rt::LogLevel::info;
    (void)log_->try_log(level, "state {} -> {} (trip reason {}, causes {})",
                        rt::RtNamed{static_cast<std::uint64_t>(last_state_), state_name},
                        rt::RtNamed{static_cast<std::uint64_t>(s.state), state_name},
                        rt::RtNamed{static_cast<std::uint64_t>(s.trip_reason), reason_name},
                        rt::RtNamed{s.causes, causes_name});
  }
  last_state_ = s.state;
  last_out_ = out;
}

void Watchdog::make_safe() noexcept {
  (void)chip_.set(relay_, false);
  (void)chip_.set(brake_, false);
}

}  // namespace fsae::safety
