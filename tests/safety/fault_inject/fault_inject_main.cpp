// The fault-injection harness behind scripts/fault-inject (issue 5, item 5): runs the real
// fsae-watchdog and fsae-basestation, a control-heartbeat stand-in and the simulated safety
// hardware, injects each fault many times, and prints fault, expected reaction, trials,
// reaction time p50/p99/max, limit and pass; --json writes the same rows.
#include <sys/wait.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "safety/link_receiver.hpp"
#include "tests/safety/fault_inject/bench.hpp"

namespace {

using namespace fsae::safety;
using namespace fsae::safety::test;
using fsae::rt::monotonic_now_ns;
namespace msg = fsae::msg;

struct Row {
  std::string fault, expected;
  std::vector<double> ms;        // reaction times; empty for "refused / dropped" rows
  std::vector<double> lower_ms;  // lower bounds of the same reactions (checked against min_ms)
  std::vector<double> rx_ms;     // heartbeat rows: the watchdog's arrival stamp - the send
  int trials = 0;
  double limit_ms = NAN;
  double min_ms = NAN;  // "never earlier than"
  bool pass = true;
  std::string note;
  int setup_retries = 0;
  std::string setup_log;  // what each failed set-up saw
};

// Set-up (arming into Ready or Driving, and the moments before the fault) is not what a row
// measures. A set-up that fails, e.g. a trip because the VM stalled the stand-in for 30 ms
// (RESULTS.md), is tried again, at most kSetupRetries times per row; every retry is counted
// in the row and printed with what the watchdog said, and a trial whose set-up still fails
// is a failed trial.
constexpr int kSetupRetries = 10;

template <class Step>
bool set_up(Bench& b, Row& r, Step step) {
  while (!step()) {
    ++r.setup_retries;
    r.setup_log += "\n    set-up retry " + std::to_string(r.setup_retries) + ": " + b.setup_error();
    if (r.setup_retries > kSetupRetries) return false;
  }
  return true;
}

Row make_row(std::string fault, std::string expected, double limit_ms = NAN, double min_ms = NAN) {
  Row r;
  r.fault = std::move(fault);
  r.expected = std::move(expected);
  r.limit_ms = limit_ms;
  r.min_ms = min_ms;
  return r;
}

// Nearest-rank percentile; q = 0 is the minimum.
double pct(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size())));
  return v[std::min(rank > 0 ? rank - 1 : 0, v.size() - 1)];
}

void finish(Row& r) {
  r.trials = std::max(r.trials, static_cast<int>(r.ms.size()));
  for (double m : r.ms) {
    if (!std::isnan(r.limit_ms) && m > r.limit_ms) r.pass = false;
    if (!std::isnan(r.min_ms) && m < r.min_ms) r.pass = false;
  }
  for (double m : r.lower_ms) {
    if (!std::isnan(r.min_ms) && m < r.min_ms) r.pass = false;
  }
  if (!r.lower_ms.empty()) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "[min %.2f ms; receive path p99 %.3f max %.3f ms]",
                  pct(r.lower_ms, 0.0), pct(r.rx_ms, 0.99), pct(r.rx_ms, 1.0));
    r.note += r.note.empty() ? buf : std::string(" ") + buf;
  }
  if (r.setup_retries > 0) {
    r.note += (r.note.empty() ? "" : " ") + std::string("[set-up retried ") +
              std::to_string(r.setup_retries) + "x]";
  }
  std::printf("  %-44s trials %4d  p50 %7.2f  max %7.2f ms  %s %s%s\n", r.fault.c_str(), r.trials,
              pct(r.ms, 0.5), pct(r.ms, 1.0), r.pass ? "pass" : "FAIL", r.note.c_str(),
              r.setup_log.c_str());
  std::fflush(stdout);
}

double ms_between(std::int64_t a, std::int64_t b) {
  return static_cast<double>(b - a) / 1e6;
}

// Time from t0 until pred(), pumping; NAN on timeout.
template <class Pred>
double react(Bench& b, std::int64_t t0, Pred pred, double limit_s = 2.0) {
  if (!b.wait(pred, limit_s)) return NAN;
  return ms_between(t0, monotonic_now_ns());
}

void record(Row& r, double ms, bool ok, const char* what) {
  if (std::isnan(ms) || !ok) {
    r.pass = false;
    if (r.note.empty()) r.note = what;
    ++r.trials;
    return;
  }
  r.ms.push_back(ms);
}

bool tripped_for(Bench& b, TripReason reason) {
  return static_cast<TripReason>(b.status().trip_reason) == reason;
}

Row base_stop(Bench& b, int n) {
  Row r = make_row("base-station STOP (GPIO button)", "brake applied (release line dropped)", 20.0);
  for (int i = 0; i < n; ++i) {
    if (!set_up(b, r, [&] { return b.to_driving(); })) {
      record(r, NAN, false, "could not reach Driving");
      continue;
    }
    const std::int64_t t0 = monotonic_now_ns();
    b.press_stop_button(true);
    const double ms = react(b, t0, [&] { return b.brake(); });
    record(r, ms, tripped_for(b, TripReason::base_stop), "wrong trip reason");
    b.press_stop_button(false);
  }
  return r;
}

Row heartbeat_loss(Bench& b, int n, const char* name, Fault fault, int delay_ms) {
  Row r = make_row(name, "trip after 200 ms, before 210 ms (timeout + 2 periods)", 210.0, 200.0);
  int taken_inside_sendto = 0;
  for (int i = 0; i < n; ++i) {
    if (!set_up(b, r, [&] { return b.to_ready() && b.settle_in_ready(0.1); })) {
      record(r, NAN, false, "could not reach Ready");
      continue;
    }
    b.proxy().set_fault(fault, 1.0, delay_ms);
    if (!b.wait([&] { return !b.relay(); }, 2.0)) {
      record(r, NAN, false, "no trip");
      continue;
    }
    // From the last valid heartbeat entering the watchdog's socket to the watchdog cycle
    // that tripped (it opens the relay in the same cycle, microseconds later). The target is
    // in watchdog periods, so our own polling of the line, which stress-ng inflates, is left
    // out. The heartbeat entered the socket while the proxy's sendto ran, so:
    //  - the reported time is from before the call: never shorter than the real one;
    //  - "never earlier" is checked from the latest moment it can have entered, the earlier
    //    of the proxy's return from sendto and the watchdog's own arrival stamp (read after
    //    ppoll saw the datagram; the FIFO 90 watchdog often takes it before the SCHED_OTHER
    //    proxy is back from sendto, 2026-12-14 full run: a trip 249.96 ms after that return);
    //  - a stamp before the send began would be a watchdog believing an arrival too early.
    const fsae::msg::WatchdogStatus st = b.status();
    const std::int64_t sent_ns = b.proxy().last_forward_ns();
    const std::int64_t entered_by_ns =
        std::min(b.proxy().last_forward_done_ns(), st.last_heartbeat_ns);
    if (st.last_heartbeat_ns < b.proxy().last_forward_done_ns()) ++taken_inside_sendto;
    if (st.last_heartbeat_ns < sent_ns) {
      record(r, NAN, false, "heartbeat stamped before it was sent, or not the last accepted");
    } else {
      r.lower_ms.push_back(ms_between(entered_by_ns, st.state_since_ns));
      r.rx_ms.push_back(ms_between(sent_ns, st.last_heartbeat_ns));
      record(r, ms_between(sent_ns, st.state_since_ns), tripped_for(b, TripReason::base_link_lost),
             "wrong trip reason");
    }
    b.proxy().set_fault(Fault::none);
  }
  r.note = "[" + std::to_string(taken_inside_sendto) + " stamped before sendto returned]";
  return r;
}

Row control_fault(Bench& b, int n, const char* name, int sig, TripReason reason) {
  Row r = make_row(name, std::string("trip (") + to_string(reason) + ")", 50.0);
  for (int i = 0; i < n; ++i) {
    if (!set_up(b, r, [&] { return b.to_ready(); })) {
      record(r, NAN, false, "could not reach Ready");
      continue;
    }
    const std::int64_t t0 = monotonic_now_ns();
    b.signal_control(sig);
    const double ms = react(b, t0, [&] { return !b.relay(); });
    record(r, ms, tripped_for(b, reason), "wrong trip reason");
    if (sig == SIGKILL) b.restart_control();
    if (sig == SIGSTOP) b.signal_control(SIGCONT);
    if (sig == SIGUSR1) b.signal_control(SIGUSR2);
  }
  return r;
}

// The watchdog process killed or stopped while Driving (brake released, relay closed): the
// external watchdog must cut drive power and apply the brake at the car (issue 13 item 5:
// the brake used to follow the process's line and the car coasted ~61 m). Timed from the
// signal to the instant the hardware applied the brake (its timer's expiry: this SCHED_OTHER
// process may look late, a real timer does not) with power cut; limit: the 100 ms timeout +
// 10 ms (the alive toggle's 5 ms period and this process noticing the last edge).
Row watchdog_death(Bench& b, int n, int sig) {
  Row r = make_row(
      sig == SIGKILL ? "SIGKILL of the watchdog, Driving" : "SIGSTOP of the watchdog, Driving",
      "hardware watchdog cuts drive power and applies the brake", 110.0);
  double max_seen_ms = 0;
  for (int i = 0; i < n; ++i) {
    if (!set_up(b, r, [&] { return b.to_driving(); })) {
      record(r, NAN, false, "could not reach Driving");
      continue;
    }
    if (b.brake_applied() || !b.drive_power()) {
      record(r, NAN, false, "brake applied or no power before the fault");
      continue;
    }
    const std::int64_t t0 = monotonic_now_ns();
    b.signal_watchdog(sig);
    const double seen_ms = react(b, t0, [&] { return b.brake_applied() && !b.drive_power(); });
    const double ms = std::isnan(seen_ms) ? NAN : ms_between(t0, b.brake_applied_since_ns());
    max_seen_ms = std::max(max_seen_ms, seen_ms);
    bool named = true;
    if (sig == SIGSTOP) {
      // Resumed, the watchdog must see on the read-back that the hardware cut power under it
      // (the base station had kept showing "driving") and trip with that reason.
      b.signal_watchdog(SIGCONT);
      named = b.wait([&] { return b.state() == State::emergency; }, 2.0) &&
              tripped_for(b, TripReason::hardware_mismatch);
    }
    record(r, ms, named, "resumed watchdog did not trip with hardware_mismatch");
    b.restart_watchdog();
  }
  char seen[64];
  std::snprintf(seen, sizeof seen, " [seen by this process: max %.2f ms]", max_seen_ms);
  r.note = (sig == SIGKILL
                ? "(signal -> brake applied, power cut at sim::SafetyHardware, 100 ms timeout) "
                : "(same; after SIGCONT: Emergency, hardware_mismatch) ") +
           r.note + seen;
  return r;
}

// The drop classes (link_receiver.hpp) each injected datagram of a fault must land in.
std::vector<RxResult> expected_drops(Fault fault) {
  switch (fault) {
    case Fault::corrupt:
      return {RxResult::bad_mac};  // the MAC covers every byte but itself; same length
    case Fault::duplicate:
    case Fault::replay:
      return {RxResult::replay};
    case Fault::reorder:
      return {RxResult::reorder};
    case Fault::insert:
      return {RxResult::truncated, RxResult::oversized, RxResult::bad_mac};
    case Fault::masquerade:
      return {RxResult::bad_mac, RxResult::wrong_type};  // another key; our status reflected
    case Fault::wrong_car:
      return {RxResult::wrong_car};
    default:
      return {};
  }
}

// A link fault that must change nothing: every injected datagram dropped and counted in its
// class, no other drop (a genuine heartbeat lost as well would be a side effect of the fault
// that the row must not hide), no forged datagram accepted, still Ready.
Row link_drop(Bench& b, Fault fault, double seconds, std::uint64_t& forged_accepted) {
  Row r =
      make_row(std::string("link: ") + to_string(fault), "dropped and counted, no state change");
  if (!set_up(b, r, [&] { return b.to_ready() && b.settle_in_ready(0.1); })) {
    record(r, NAN, false, "could not reach Ready");
    return r;
  }
  const fsae::msg::WatchdogStatus s0 = b.status();
  b.proxy().set_fault(fault, 0.3);
  b.sleep(seconds);
  const std::uint64_t injected = b.proxy().injected();
  const std::uint64_t genuine = b.proxy().genuine();
  b.proxy().set_fault(Fault::none);
  b.sleep(0.15);  // let the last ones in; nothing genuine is counted from here on
  const fsae::msg::WatchdogStatus s1 = b.status();
  const std::uint64_t dropped = s1.link_dropped - s0.link_dropped;
  const std::uint64_t accepted = s1.link_accepted - s0.link_accepted;
  const std::uint64_t after = b.proxy().genuine();  // genuine ones since set_fault(none)
  // Every acceptance beyond the genuine datagrams would be a forged one getting through.
  const std::uint64_t forged = accepted > genuine + after ? accepted - genuine - after : 0;
  forged_accepted += forged;
  const std::vector<RxResult> classes = expected_drops(fault);
  std::uint64_t in_class = 0;
  std::string other;
  for (int i = static_cast<int>(RxResult::truncated); i < kRxResultCount; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const std::uint64_t n = s1.link_by_result[k] - s0.link_by_result[k];
    if (n == 0) continue;
    const auto result = static_cast<RxResult>(i);
    if (std::find(classes.begin(), classes.end(), result) != classes.end()) {
      in_class += n;
    } else {
      other += " " + std::to_string(n) + " " + to_string(result);
    }
  }
  r.trials = static_cast<int>(injected);
  const bool ready = b.state() == State::ready;
  r.pass = ready && forged == 0 && injected > 0 && in_class == injected && dropped == injected;
  char note[200];
  std::snprintf(note, sizeof note,
                "(%llu injected, %llu dropped: %llu as expected,%s other; %llu forged accepted)",
                static_cast<unsigned long long>(injected), static_cast<unsigned long long>(dropped),
                static_cast<unsigned long long>(in_class), other.empty() ? " no" : other.c_str(),
                static_cast<unsigned long long>(forged));
  r.note = note;
  if (!ready) r.note += " [" + b.describe() + "]";
  return r;
}

// A heartbeat gap of about gap_ms: expected to trip only when gap > 200 ms (safety.base_timeout_s).
Row heartbeat_gap(Bench& b, int n, int hold_ms, bool expect_trip) {
  char name[64];
  std::snprintf(name, sizeof name, "heartbeat gap ~%d ms (%s the timeout)", hold_ms + 30,
                expect_trip ? "over" : "under");
  Row r = make_row(name, expect_trip ? "trip" : "no trip");
  for (int i = 0; i < n; ++i) {
    if (!set_up(b, r, [&] { return b.to_ready(); })) {
      record(r, NAN, false, "could not reach Ready");
      continue;
    }
    const std::int64_t last = b.proxy().last_forward_ns();
    (void)b.wait([&] { return b.proxy().last_forward_ns() != last; }, 1.0);
    b.proxy().set_fault(Fault::drop_all);
    b.sleep(hold_ms / 1000.0);
    b.proxy().set_fault(Fault::none);
    b.sleep(0.1);
    const bool tripped = b.state() == State::emergency;
    ++r.trials;
    if (tripped != expect_trip) r.pass = false;
  }
  return r;
}

Row control_freeze(Bench& b, int n, int freeze_ms, bool expect_trip) {
  char name[64];
  std::snprintf(name, sizeof name, "control frozen %d ms (%s 30 ms)", freeze_ms,
                expect_trip ? "over" : "under");
  Row r = make_row(name, expect_trip ? "trip" : "no trip");
  for (int i = 0; i < n; ++i) {
    if (!set_up(b, r, [&] { return b.to_ready(); })) {
      record(r, NAN, false, "could not reach Ready");
      continue;
    }
    b.signal_control(SIGUSR1);
    b.sleep(freeze_ms / 1000.0);
    b.signal_control(SIGUSR2);
    b.sleep(0.05);
    ++r.trials;
    if ((b.state() == State::emergency) != expect_trip) r.pass = false;
  }
  return r;
}

std::vector<Row> interlocks(Bench& b) {
  std::vector<Row> rows;
  {
    Row r = make_row("interlock: GO held from power-up through Ready", "never Driving");
    bool ok = b.leave_ready() && b.set_go(true) && b.to_ready();
    b.sleep(5.2);
    ok = ok && b.state() == State::ready;
    (void)b.set_go(false);
    r.trials = 1;
    r.pass = ok;
    rows.push_back(r);
  }
  {
    Row r = make_row("interlock: GO before the 5 s ready delay", "refused, and not later either");
    bool ok = b.set_go(false) && b.leave_ready() && b.to_ready();
    b.sleep(1.0);
    ok = ok && b.set_go(true);
    b.sleep(0.2);
    ok = ok && b.state() == State::ready;
    b.sleep(4.5);  // past the delay: still no fresh edge
    ok = ok && b.state() == State::ready && b.status().rejected_go > 0;
    (void)b.set_go(false);
    r.trials = 1;
    r.pass = ok;
    rows.push_back(r);
  }
  {
    Row r = make_row("interlock: throttle pedal during arming", "arming aborted, relay open");
    (void)b.to_ready();
    b.press(Lines::estop, true);  // trip, then reset to Off
    (void)b.wait([&] { return b.state() == State::emergency; }, 1.0);
    b.press(Lines::estop, false);
    b.sleep(0.05);
    (void)b.type("Ry");
    bool ok = b.wait([&] { return b.state() == State::off; }, 2.0);
    b.sleep(0.55);  // the reset pulse ends
    b.press(Lines::arm, true);
    ok = ok &&
         b.wait([&] { return static_cast<ArmStep>(b.status().arm_step) >= ArmStep::confirm; }, 2.0);
    b.press(Lines::throttle, true);
    ok = ok && b.wait([&] { return b.state() == State::off; }, 1.0);
    ok = ok && static_cast<ArmFault>(b.status().last_arm_fault) == ArmFault::throttle_pressed &&
         !b.relay();
    b.press(Lines::throttle, false);
    b.press(Lines::arm, false);
    r.trials = 1;
    r.pass = ok;
    rows.push_back(r);
  }
  {
    Row r = make_row("interlock: reset while a cause persists", "reset refused, stays Emergency");
    bool ok = b.to_ready();
    b.press(Lines::estop, true);
    ok = ok && b.wait([&] { return b.state() == State::emergency; }, 1.0);
    const std::uint32_t rejected = b.status().rejected_reset;
    (void)b.type("Ry");
    b.sleep(0.7);
    ok = ok && b.state() == State::emergency && b.status().rejected_reset > rejected;
    b.press(Lines::estop, false);
    r.trials = 1;
    r.pass = ok;
    rows.push_back(r);
  }
  return rows;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"fault injection against fsae-watchdog (issue 5)"};
  bool quick = false;
  std::string json_path;
  std::uint64_t seed = 1;
  int trials = 100;
  BenchPaths paths;
  app.add_flag("--quick", quick, "Few trials per fault (CI)");
  app.add_option("--json", json_path, "Write the rows as JSON");
  app.add_option("--seed", seed, "Seed of the UDP proxy's fault choices");
  app.add_option("--trials", trials, "Trials per timed fault (full run)");
  app.add_option("--watchdog", paths.watchdog_bin)->required();
  app.add_option("--basestation", paths.basestation_bin)->required();
  app.add_option("--standin", paths.standin_bin)->required();
  app.add_option("--control", paths.control_bin,
                 "fsae-control, for the rows that kill and stop the real control process");
  bool stop_only = false;
  app.add_flag("--stop-only", stop_only, "Only the base-station STOP row (debugging)");
  bool control_only = false;
  app.add_flag("--control-only", control_only,
               "Only the rows that kill and stop the control process (debugging)");
  bool watchdog_only = false;
  app.add_flag("--watchdog-only", watchdog_only,
               "Only the rows that kill and stop the watchdog (debugging)");
  bool link_only = false;
  app.add_flag("--link-only", link_only, "Only the dropped-datagram link rows (debugging)");
  int max_lost = UdpProxy::kDefaultMaxLostInARow;
  app.add_option("--max-lost-in-a-row", max_lost,
                 "Genuine heartbeats a corruption may destroy in a row (-1: no cap)");
  CLI11_PARSE(app, argc, argv);
  if (!crypto_init()) return 1;
  const int n = quick ? 3 : trials;
  std::vector<Row> rows;
  std::uint64_t forged = 0;
  try {
    Bench b(paths, seed);
    std::printf("fault injection: seed %llu, %s\n", static_cast<unsigned long long>(seed),
                quick ? "quick" : "full");
    const auto add = [&](Row r) {
      finish(r);
      rows.push_back(std::move(r));
    };
    b.proxy().set_max_lost_in_a_row(max_lost);
    const auto link_rows = [&] {
      for (Fault f : {Fault::corrupt, Fault::duplicate, Fault::reorder, Fault::insert,
                      Fault::masquerade, Fault::wrong_car, Fault::replay}) {
        add(link_drop(b, f, quick ? 1.0 : 5.0, forged));
      }
    };
    if (watchdog_only) {
      add(watchdog_death(b, quick ? 3 : std::min(n, 20), SIGKILL));
      add(watchdog_death(b, quick ? 3 : std::min(n, 20), SIGSTOP));
      throw std::runtime_error("--watchdog-only: done");
    }
    if (link_only) {
      link_rows();
      throw std::runtime_error("--link-only: done");
    }
    if (!control_only) {
      add(base_stop(b, quick ? 2 : n));
      if (stop_only) throw std::runtime_error("--stop-only: done");
      add(heartbeat_loss(b, n, "link: loss (all heartbeats)", Fault::drop_all, 0));
      // Longer than watchdog.link_max_age_s (0.2 s): every datagram arrives stale.
      add(heartbeat_loss(b, n, "link: delay (300 ms on every datagram)", Fault::delay, 300));
      link_rows();
    }
    add(control_fault(b, n, "control process SIGKILL", SIGKILL, TripReason::control_dead));
    add(control_fault(b, n, "control process SIGSTOP", SIGSTOP, TripReason::control_stopped));
    if (!paths.control_bin.empty()) {
      // The same faults with fsae-control's own loop writing the heartbeat.
      b.use_control(ControlWriter::fsae_control);
      add(control_fault(b, n, "fsae-control SIGKILL", SIGKILL, TripReason::control_dead));
      add(control_fault(b, n, "fsae-control SIGSTOP", SIGSTOP, TripReason::control_stopped));
      b.use_control(ControlWriter::standin);  // the frozen rows need the stand-in's freeze
    }
    if (!control_only) {  // with --control-only, straight to the table
      add(control_fault(b, n, "control heartbeat frozen", SIGUSR1, TripReason::control_frozen));
      // Each trial waits the 5 s ready delay: 20 in a full run.
      add(watchdog_death(b, quick ? 3 : std::min(n, 20), SIGKILL));
      add(watchdog_death(b, quick ? 3 : std::min(n, 20), SIGSTOP));
      add(heartbeat_gap(b, quick ? 2 : 10, 120, false));
      add(heartbeat_gap(b, quick ? 2 : 10, 270, true));
      add(control_freeze(b, quick ? 2 : 10, 15, false));
      add(control_freeze(b, quick ? 2 : 10, 45, true));
      // CPU starvation next to the watchdog: every CPU busy with stress-ng for this block.
      const pid_t stress = ::fork();
      if (stress == 0) {
        ::execlp("stress-ng", "stress-ng", "--cpu", "0", "--timeout", "600s", "--quiet",
                 static_cast<char*>(nullptr));
        _exit(127);
      }
      b.sleep(0.5);
      int stress_status = 0;
      const bool stress_running = ::waitpid(stress, &stress_status, WNOHANG) == 0;
      Row loss = heartbeat_loss(b, n, "link: loss, under stress-ng --cpu 0", Fault::drop_all, 0);
      Row kill = control_fault(b, n, "control SIGKILL, under stress-ng --cpu 0", SIGKILL,
                               TripReason::control_dead);
      if (stress_running) {
        ::kill(stress, SIGINT);
        ::waitpid(stress, nullptr, 0);
      } else {
        loss.pass = kill.pass = false;
        loss.note = kill.note = "(stress-ng did not start)";
      }
      add(loss);
      add(kill);
      for (Row& r : interlocks(b)) add(r);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fault-inject: %s\n", e.what());
    return 2;
  }

  bool all = forged == 0;
  std::printf(
      "\n| fault | expected reaction | trials | p50 ms | p99 ms | max ms | limit ms | pass |\n"
      "|---|---|---|---|---|---|---|---|\n");
  nlohmann::json out = {{"rows", nlohmann::json::array()}, {"forged_accepted", forged}};
  for (const Row& r : rows) {
    all = all && r.pass;
    const auto num = [](double v) { return std::isnan(v) ? nlohmann::json() : nlohmann::json(v); };
    const auto cell = [](double v) {
      char buf[32];
      if (std::isnan(v)) return std::string("-");
      std::snprintf(buf, sizeof buf, "%.2f", v);
      return std::string(buf);
    };
    std::printf("| %s %s | %s | %d | %s | %s | %s | %s | %s |\n", r.fault.c_str(), r.note.c_str(),
                r.expected.c_str(), r.trials, cell(pct(r.ms, 0.5)).c_str(),
                cell(pct(r.ms, 0.99)).c_str(), cell(pct(r.ms, 1.0)).c_str(),
                cell(r.limit_ms).c_str(), r.pass ? "yes" : "NO");
    out["rows"].push_back({{"fault", r.fault},
                           {"expected", r.expected},
                           {"trials", r.trials},
                           {"p50_ms", num(pct(r.ms, 0.5))},
                           {"p99_ms", num(pct(r.ms, 0.99))},
                           {"max_ms", num(pct(r.ms, 1.0))},
                           {"limit_ms", num(r.limit_ms)},
                           {"pass", r.pass},
                           {"setup_retries", r.setup_retries},
                           {"note", r.note}});
  }
  std::printf("forged, replayed or reordered datagrams accepted: %llu\n",
              static_cast<unsigned long long>(forged));
  if (!json_path.empty()) {
    std::ofstream(json_path + ".tmp") << out.dump(1) << "\n";
    std::filesystem::rename(json_path + ".tmp", json_path);
  }
  return all ? 0 : 1;
}
