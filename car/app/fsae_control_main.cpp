// fsae-control: the real-time control process of the car.
//   fsae-control [--devices DIR/devices.json] [--config F] [--set K=V]...   the whole job
//   fsae-control --loop-only ...          the loop machinery alone (jitter measurement)
//   fsae-control ctl [--shm NAME] [--timeout-s S] WORDS...   one operator command
// The whole job runs the device threads, the RT loop around ControlCycle, the control and
// safety segments and the map and saver threads (control_job.hpp).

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
#include <sstream>

#include "car/app/app_params.hpp"
#include "car/app/control_job.hpp"
#include "car/app/ctl_tool.hpp"
#include "car/app/loop_only_job.hpp"
#include "car/app/safety_link_params.hpp"
#include "config/cli.hpp"
#include "deploy/notify/journal_log.hpp"
#include "deploy/notify/notifier.hpp"
#include "ipc/shm_segment.hpp"
#include "msg/control_segment.hpp"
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

// `ctl [--shm NAME] [--timeout-s S] WORDS...`, parsed by hand: the words themselves may carry
// options (`mode autonomous --laps 3`) that are the command's, not the tool's.
int run_ctl(int argc, char** argv) {
  fsae::car::CtlOptions options;
  std::vector<std::string> words;
  int i = 2;
  for (; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--shm") {
      options.control_shm_name = argv[i + 1];
    } else if (flag == "--timeout-s") {
      char* end = nullptr;
      options.reply_timeout_s = std::strtod(argv[i + 1], &end);
      if (*end != '\0' || !(options.reply_timeout_s > 0 && options.reply_timeout_s <= 60)) {
        std::fprintf(stderr, "fsae-control ctl: --timeout-s must be in (0, 60] s, got '%s'\n",
                     argv[i + 1]);
        return 2;
      }
    } else {
      break;
    }
  }
  for (; i < argc; ++i) words.emplace_back(argv[i]);
  return fsae::car::run_ctl_blocking(options, words, std::cout, std::cerr);
}

struct Reports {
  std::string report_json, histogram_file;
};

void finish(const nlohmann::ordered_json& report, const Reports& out,
            const fsae::rt::LatencyHistogram& wake) {
  const std::string text = report.dump(2) + "\n";
  if (!out.report_json.empty()) write_file_atomically(out.report_json, text);
  if (!out.histogram_file.empty()) {
    write_file_atomically(out.histogram_file, fsae::rt::format_histogram_file(wake));
  }
  std::cout << text;
}

void warn_failed_steps(const std::shared_ptr<spdlog::logger>& logger,
                       const fsae::rt::RtSetupReport& setup) {
  for (const auto& step : setup.steps) {
    if (step.result == fsae::rt::StepResult::failed) {
      logger->warn("RT set-up step {} failed ({}); running without it", step.step, step.detail);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc >= 2 && std::string(argv[1]) == "ctl") return run_ctl(argc, argv);
  CLI::App app{"fsae-control: the real-time control process of the car"};
  fsae::config::CliOptions config_options;
  fsae::config::add_config_options(app, config_options);
  bool loop_only = false;
  std::string rate_hz, duration_s, load_us, cpu, priority, safety_shm, devices_file;
  Reports reports;
  app.add_flag("--loop-only", loop_only, "Run the loop machinery with no sensors (jitter test)");
  app.add_option("--devices", devices_file,
                 "fsae-sim's devices.json: device paths and the lidar port from the simulator");
  app.add_option("--rate-hz", rate_hz, "Same as --set loop.rate_hz=R");
  app.add_option("--duration-s", duration_s,
                 "Same as --set loop_only.duration_s=D (--loop-only) or car.app.duration_s=D");
  app.add_option("--load-us", load_us, "Same as --set loop_only.synthetic_load_us=L");
  app.add_option("--cpu", cpu, "Same as --set loop.cpu=N");
  app.add_option("--priority", priority, "Same as --set loop.fifo_priority=P");
  app.add_option("--report-json", reports.report_json, "Write the loop report here");
  app.add_option("--histogram-file", reports.histogram_file,
                 "Write the wake-up latency histogram here (cyclictest --histfile layout)");
  app.add_option("--safety-shm", safety_shm, "Same as --set safety_link.shm_name=NAME");
  CLI11_PARSE(app, argc, argv);

  auto logger = spdlog::stderr_color_mt("fsae-control");
  (void)fsae::deploy::use_journal_levels(*logger);  // under systemd: "<4>..." = warning
  fsae::config::Loader loader;
  fsae::rt::LoopParams loop{};
  fsae::car::LoopOnlyParams loop_job{};
  fsae::car::JobSettings job{};
  fsae::car::bind_control_sections(loader, loop, loop_job, job, !loop_only);
  // The shortcut flags are overrides like --set, applied after it, with the same checks.
  const auto shortcut = [&](const std::string& key, const std::string& value) {
    if (!value.empty()) config_options.overrides.push_back(key + "=" + value);
  };
  shortcut("loop.rate_hz", rate_hz);
  shortcut(loop_only ? "loop_only.duration_s" : "car.app.duration_s", duration_s);
  shortcut("loop_only.synthetic_load_us", load_us);
  shortcut("loop.cpu", cpu);
  shortcut("loop.fifo_priority", priority);
  shortcut("safety_link.shm_name", safety_shm);
  try {
    if (fsae::config::apply_config_options(config_options, loader, std::cout)) return 0;
    job.loop = loop;
    std::ostringstream effective;
    loader.print(effective);
    job.config_toml = effective.str();
    job.devices.endpoints =
        fsae::car::endpoints_from_config(job.devices.links, job.devices.lowlevel, job.devices.ibeo);
    if (!devices_file.empty()) {
      std::ifstream in(devices_file);
      if (!in) throw std::runtime_error(devices_file + ": cannot read (is fsae-sim running?)");
      std::stringstream text;
      text << in.rdbuf();
      job.devices.endpoints =
          fsae::car::apply_devices_json(job.devices.endpoints, text.str(), devices_file);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fsae-control: %s\n", e.what());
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
    if (loop_only) {
      fsae::car::LoopOnlyJob loop_job_runner(loop, loop_job);
      std::optional<fsae::car::ControlHeartbeatWriter> heartbeat;
      if (!job.safety_link.shm_name.empty()) {
        heartbeat.emplace(
            job.safety_link.shm_name,
            std::chrono::milliseconds(std::llround(job.safety_link.attach_wait_s * 1e3)));
        logger->info("writing the control heartbeat into {}", job.safety_link.shm_name);
      }
      logger->info("loop-only: {} Hz for {} s, priority {}, cpu {}, synthetic load {} us",
                   loop.rate_hz, loop_job.duration_s, loop.fifo_priority, loop.cpu,
                   loop_job.synthetic_load_us);
      fsae::car::LoopOnlyResult result =
          loop_job_runner.run_blocking(rt_log, g_stop, heartbeat ? &*heartbeat : nullptr);
      result.setup.steps.insert(result.setup.steps.begin(), housekeeping);
      drain.stop();
      warn_failed_steps(logger, result.setup);
      finish(fsae::car::to_report_json(result), reports, loop_job_runner.wake_latency());
      return 0;
    }
    fsae::car::ControlJob control_job(
        job, [&](const std::string& s) { logger->info("{}", s); },
        [&](const std::string& s) { logger->warn("{}", s); });
    if (const std::string refused = control_job.start_blocking(); !refused.empty()) {
      drain.stop();
      std::fprintf(stderr, "fsae-control: %s\n", refused.c_str());
      return 2;
    }
    logger->info("running: {} Hz, gps {}, imu {}, lidar {}:{}, lowlevel {}; state in {}",
                 loop.rate_hz, job.devices.endpoints.gps_path, job.devices.endpoints.imu_path,
                 job.devices.endpoints.lidar_host, job.devices.endpoints.lidar_port,
                 job.devices.endpoints.lowlevel_path, job.app.control_shm_name);
    // systemd (Type=notify): ready once every device is up; pinged only while the loop meets
    // its deadlines: its cycle advanced and no miss in the last second of cycles. The loop's
    // own published state carries both counters, so the RT thread makes no system call for it.
    const fsae::deploy::Notifier notifier = fsae::deploy::Notifier::from_environment();
    (void)notifier.send_blocking(fsae::deploy::ready_message("devices up, loop running"));
    std::optional<fsae::deploy::LivenessPinger> pinger;
    std::optional<fsae::ipc::ShmObject<fsae::msg::ControlShm>> own_state;
    if (notifier.ping_interval_ns() > 0) {
      own_state.emplace(fsae::ipc::ShmObject<fsae::msg::ControlShm>::attach(
          job.app.control_shm_name, std::chrono::seconds(1)));
      pinger.emplace(notifier, static_cast<std::uint64_t>(std::llround(loop.rate_hz)),
                     [&]() -> std::optional<fsae::deploy::LoopSample> {
                       fsae::msg::VehicleState s{};
                       if (!(*own_state)->state.try_load(s)) return std::nullopt;
                       return fsae::deploy::LoopSample{s.cycle, s.deadline_misses};
                     });
    }
    fsae::car::JobResult result = control_job.run_blocking(rt_log, g_stop, job.app.duration_s);
    pinger.reset();
    (void)notifier.send_blocking(fsae::deploy::stopping_message());
    result.loop.setup.steps.insert(result.loop.setup.steps.begin(), housekeeping);
    drain.stop();
    warn_failed_steps(logger, result.loop.setup);
    nlohmann::ordered_json report = fsae::car::to_report_json(result);
    if (!result.run_dir.empty()) {
      report["run"] = fsae::car::to_run_json(result.run, result.run_dir);
      write_file_atomically(std::filesystem::path(result.run_dir) / "summary.json",
                            report.dump(2) + "\n");
    }
    finish(report, reports, control_job.wake_latency());
  } catch (const std::exception& e) {
    logger->error("{}", e.what());
    return 1;
  }
  return 0;
}
