// fsae-watchdog: the safety supervisor process (design.md §2, §5). Highest RT priority, fixed
// rate; the loop thread runs Watchdog::cycle() and nothing else. Start-up opens every resource
// and fails with a message naming what is wrong; after that the loop neither allocates nor
// sleeps except in its clock_nanosleep.

#include <sodium.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <iostream>

#include "config/cli.hpp"
#include "deploy/notify/journal_log.hpp"
#include "deploy/notify/notifier.hpp"
#include "drivers/gpio/gpio_params.hpp"
#include "ipc/shm_segment.hpp"
#include "rt/rt_log_drain.hpp"
#include "rt/rt_thread.hpp"
#include "safety/link/key_file.hpp"
#include "safety/safety_params.hpp"
#include "safety/watchdog/watchdog.hpp"
#include "safety/watchdog/watchdog_loop.hpp"

namespace {

std::atomic<bool> g_stop{false};
extern "C" void on_signal(int) {
  g_stop.store(true);
}

fsae::rt::RtThreadConfig thread_config(const fsae::safety::WatchdogParams& p) {
  fsae::rt::RtThreadConfig c;
  c.fifo_priority = p.fifo_priority;
  c.cpu = p.cpu;
  c.lock_memory = p.lock_memory;
  c.require_rt = p.require_rt;
  c.hold_cpu_dma_latency = false;  // the control loop holds it; 200 Hz does not need it
  c.prefault_stack_bytes = 64 * 1024;
  c.prefault_heap_bytes = 1024 * 1024;
  return c;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace fsae;
  CLI::App app{"fsae-watchdog: the safety supervisor (trip relay, brake interlock, heartbeats)"};
  config::CliOptions config_options;
  config::add_config_options(app, config_options);
  CLI11_PARSE(app, argc, argv);

  safety::SafetyParams safety_params{};
  safety::WatchdogParams params{};
  drivers::gpio::GpioParams gpio_params{};
  config::Loader loader;
  loader.bind(safety::safety_section(), safety_params);
  loader.bind(safety::watchdog_section(), params);
  loader.bind(drivers::gpio::gpio_section(), gpio_params);
  try {
    if (config::apply_config_options(config_options, loader, std::cout)) return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fsae-watchdog: %s\n", e.what());
    return 2;
  }

  auto logger = spdlog::stderr_color_mt("fsae-watchdog");
  (void)deploy::use_journal_levels(*logger);  // under systemd: "<4>..." = warning
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  try {
    if (!safety::crypto_init()) throw std::runtime_error("libsodium failed to initialise");
    const safety::LinkKey key = safety::load_key_file(params.key_file);
    safety::UdpSocket socket(params.bind_address, params.port);
    auto chip = drivers::gpio::open_chip(gpio_params);
    auto shm = ipc::ShmObject<msg::SafetyShm>::create(params.shm_name, ipc::IfExists::replace);
    std::uint64_t car_session = 0;
    while (car_session == 0) randombytes_buf(&car_session, sizeof car_session);

    rt::RtLog rt_log;
    rt::RtLogDrain drain(rt_log, logger);
    safety::Watchdog watchdog(safety::to_supervisor_config(safety_params), params, gpio_params, key,
                              car_session, socket, *chip, *shm, &rt_log);
    const rt::RtThreadConfig tc = thread_config(params);
    const rt::RtSetupReport process_setup = rt::setup_process_memory(tc);
    const auto period_ns = static_cast<std::int64_t>(std::llround(1e9 / params.rate_hz));
    rt::LoopAccounting accounting(period_ns, 20000);
    bool refused = false;
    logger->info("running: {} Hz, udp {}:{}, car {}, shm {}, gpio {}", params.rate_hz,
                 params.bind_address, socket.port(), params.car_id, params.shm_name, chip->name());
    // systemd (Type=notify): ready once the key, socket, GPIO and segment are open; pinged only
    // while the supervisor's cycle counter advances (read from the status it publishes).
    const deploy::Notifier notifier = deploy::Notifier::from_environment();
    (void)notifier.send_blocking(deploy::ready_message("supervising, state off"));
    deploy::LivenessPinger pinger(notifier, 0, [&]() -> std::optional<deploy::LoopSample> {
      msg::WatchdogStatus status{};
      if (!shm->watchdog.try_load(status)) return std::nullopt;
      return deploy::LoopSample{status.cycles, 0};
    });
    {
      rt::RtThread thread("fsae-watchdog", tc, 256 * 1024, [&](const rt::RtSetupReport& r) {
        if (tc.require_rt && !(process_setup.all_ok() && r.all_ok())) {
          refused = true;
          return;
        }
        for (const auto& step : r.steps) {
          if (step.result == rt::StepResult::failed) {
            (void)rt_log.try_log(rt::LogLevel::warn, "an RT set-up step failed; running without");
          }
        }
        safety::run_watchdog_loop_blocking(watchdog, socket.fd(), accounting,
                                           rt::monotonic_now_ns(), g_stop);
      });
      thread.join();
    }
    watchdog.make_safe();
    (void)notifier.send_blocking(deploy::stopping_message());
    drain.stop();
    if (refused) {
      logger->error("RT set-up failed and watchdog.require_rt is set: {}",
                    process_setup.failures());
      return 1;
    }
    const auto& s = watchdog.supervisor().state();
    const auto& lc = accounting.counters();
    logger->info(
        "stopped after {} cycles ({} deadline misses, {} overruns); state {}, trips {}, "
        "link dropped {}",
        lc.cycles, lc.deadline_misses, lc.overruns, safety::to_string(s.state), s.trips,
        watchdog.link().counters().dropped());
  } catch (const std::exception& e) {
    logger->error("{}", e.what());
    return 1;
  }
  return 0;
}
