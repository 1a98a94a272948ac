// fsae-control: the real-time control process. For now it runs the loop machinery alone
// (--loop-only), which measures wake-up jitter and deadline misses and, given the watchdog's
// segment (--safety-shm), writes the control heartbeat the watchdog supervises. Sensors,
// fusion and control are not wired into the process yet (the benchmarks wire them in-process).

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>

#include "config/cli.hpp"
#include "car/app/loop_only_job.hpp"
#include "car/app/safety_link_params.hpp"
#include "rt/histogram_file.hpp"
#include "rt/rt_log_drain.hpp"

namespace {

std::atomic<bool> g_stop{false};
extern "C" void on_signal(int) {
  g_stop.store(true);
}

// Writes beside the target then renames, so a reader never sees a half-written report.
void write_file_atomically(const std::filesystem::path& path, const std::string& text) {
  const std::filesystem::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    if (!out) throw std::runtime_error(tmp.string() + ": cannot open for writing");
    out << text;
    out.flush();
    if (!out) throw std::runtime_error(tmp.string() + ": write failed");
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"fsae-control: the real-time control process of the car"};
  fsae::config::CliOptions config_options;
  fsae::config::add_config_options(app, config_options);
  bool loop_only = false;
  std::string rate_hz, duration_s, load_us, cpu, priority, report_json, histogram_file;
  std::string safety_shm;
  app.add_flag("--loop-only", loop_only, "Run the loop machinery with no sensors (jitter test)");
  app.add_option("--rate-hz", rate_hz, "Same as --set loop.rate_hz=R");
  app.add_option("--duration-s", duration_s, "Same as --set loop_only.duration_s=D");
  app.add_option("--load-us", load_us, "Same as --set loop_only.synthetic_load_us=L");
  app.add_option("--cpu", cpu, "Same as --set loop.cpu=N");
  app.add_option("--priority", priority, "Same as --set loop.fifo_priority=P");
  app.add_option("--report-json", report_json, "Write the loop report here");
  app.add_option("--histogram-file", histogram_file,
                 "Write the wake-up latency histogram here (cyclictest --histfile layout)");
  app.add_option("--safety-shm", safety_shm, "Same as --set safety_link.shm_name=NAME");
  CLI11_PARSE(app, argc, argv);

  auto logger = spdlog::stderr_color_mt("fsae-control");
  fsae::config::Loader loader;
  fsae::rt::LoopParams loop{};
  fsae::car::LoopOnlyParams job{};
  fsae::car::SafetyLinkParams safety_link{};
  loader.bind(fsae::rt::loop_section(), loop);
  loader.bind(fsae::car::loop_only_section(), job);
  loader.bind(fsae::car::safety_link_section(), safety_link);
  // The shortcut flags are overrides like --set, applied after it, with the same checks.
  const auto shortcut = [&](const std::string& key, const std::string& value) {
    if (!value.empty()) config_options.overrides.push_back(key + "=" + value);
  };
  shortcut("loop.rate_hz", rate_hz);
  shortcut("loop_only.duration_s", duration_s);
  shortcut("loop_only.synthetic_load_us", load_us);
  shortcut("loop.cpu", cpu);
  shortcut("loop.fifo_priority", priority);
  shortcut("safety_link.shm_name", safety_shm);
  try {
    if (fsae::config::apply_config_options(config_options, loader, std::cout)) return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fsae-control: %s\n", e.what());
    return 2;
  }
  if (!loop_only) {
    std::fprintf(stderr,
                 "fsae-control: only --loop-only is available in this version (the sensor and "
                 "control jobs come with the drivers, estimation and control parts)\n");
    return 2;
  }

  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  try {
    // Before any thread starts, so the logger thread inherits the mask; the loop thread then
    // pins itself onto the RT CPU.
    const fsae::rt::StepStatus housekeeping = fsae::rt::keep_off_cpu(loop.cpu);
    fsae::rt::RtLog rt_log;
    fsae::rt::RtLogDrain drain(rt_log, logger);
    fsae::car::LoopOnlyJob loop_job(loop, job);
    std::optional<fsae::car::ControlHeartbeatWriter> heartbeat;
    if (!safety_link.shm_name.empty()) {
      heartbeat.emplace(safety_link.shm_name,
                        std::chrono::milliseconds(std::llround(safety_link.attach_wait_s * 1e3)));
      logger->info("writing the control heartbeat into {}", safety_link.shm_name);
    }
    logger->info("loop-only: {} Hz for {} s, priority {}, cpu {}, synthetic load {} us",
                 loop.rate_hz, job.duration_s, loop.fifo_priority, loop.cpu, job.synthetic_load_us);
    fsae::car::LoopOnlyResult result =
        loop_job.run_blocking(rt_log, g_stop, heartbeat ? &*heartbeat : nullptr);
    result.setup.steps.insert(result.setup.steps.begin(), housekeeping);
    drain.stop();
    for (const auto& step : result.setup.steps) {
      if (step.result == fsae::rt::StepResult::kFailed) {
        logger->warn("RT set-up step {} failed ({}); running without it", step.step, step.detail);
      }
    }
    const std::string report = fsae::car::to_report_json(result).dump(2) + "\n";
    if (!report_json.empty()) write_file_atomically(report_json, report);
    if (!histogram_file.empty()) {
      write_file_atomically(histogram_file,
                            fsae::rt::format_histogram_file(loop_job.wake_latency()));
    }
    std::cout << report;
  } catch (const std::exception& e) {
    logger->error("{}", e.what());
    return 1;
  }
  return 0;
}
