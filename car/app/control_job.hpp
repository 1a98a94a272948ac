#pragma once
// `fsae-control` without --loop-only: the whole job around the one control cycle. The device
// threads fill their rings; the RT loop at loop.rate_hz drains every ring into fixed arrays,
// reads the watchdog's status, steps ControlCycle, pushes the command to the low-level writer
// (and wakes it), beats the control heartbeat, publishes the vehicle state in the control
// segment and answers operator commands there. A map thread (non-RT) fills the cycle's map
// buffer when a load_map names a segment slot; a saver thread writes a finished recording
// atomically into the run directory's maps/ (car/run: one
// writer thread records captures, cycles and events there). Nothing on the loop allocates, locks,
// formats or sleeps except its clock_nanosleep.

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "car/app/app_params.hpp"
#include "car/app/device_threads.hpp"
#include "car/app/loop_only_params.hpp"
#include "car/app/rt_loop.hpp"
#include "car/app/safety_link_params.hpp"
#include "car/cycle/cycle_config.hpp"
#include "car/run/run_writer.hpp"
#include "config/params.hpp"
#include "rt/loop_params.hpp"
#include "rt/readiness/readiness.hpp"
#include "rt/readiness/readiness_params.hpp"
#include "rt/rt_log.hpp"

namespace fsae::car {

struct JobSettings {
  rt::LoopParams loop;
  SafetyLinkParams safety_link;
  AppParams app;
  DeviceSettings devices;
  CycleConfig cycle;
  rt::ReadinessParams rtcheck;
  std::string config_toml;  // the effective config, copied into the run directory
};

struct JobResult {
  LoopResult loop;
  std::array<DeviceReport, msg::kDeviceCount> devices{};
  std::array<std::uint64_t, msg::kDeviceCount + 2> ring_drops{};  // + lidar objects, ll errors
  drivers::LowLevelWriterCounters writer;
  rt::LatencySummary release_to_write, imu_to_write, gps_to_write;
  std::uint64_t operator_commands = 0, replies_dropped = 0;
  std::uint64_t maps_offered = 0, maps_saved = 0;
  std::uint64_t watchdog_attachments = 0;
  std::string run_dir;  // "" when none was made
  RunTotals run;
};

class ControlJob {
 public:
  using Log = std::function<void(const std::string&)>;
  // Builds everything (allocates). Throws std::invalid_argument for a config that cannot run.
  ControlJob(const JobSettings& settings, Log info, Log warn);
  ~ControlJob();
  ControlJob(const ControlJob&) = delete;
  ControlJob& operator=(const ControlJob&) = delete;

  // Creates the control segment, attaches to the watchdog's, opens and starts every device.
  // "" or the refusal, naming what is missing (the caller exits 2).
  [[nodiscard]] std::string start_blocking();
  // Runs the loop until stop_requested (or loop duration_s > 0 has passed). Blocks.
  JobResult run_blocking(rt::RtLog& log, const std::atomic<bool>& stop_requested,
                         double duration_s);
  // The wake-up latency histogram of the last run (for --histogram-file).
  [[nodiscard]] const rt::LatencyHistogram& wake_latency() const noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Binds every section fsae-control reads (the whole job's only when whole_job), so its
// --print-config, the run directory's config.toml and fsae-replay agree on one list.
void bind_control_sections(config::Loader& loader, rt::LoopParams& loop, LoopOnlyParams& loop_only,
                           JobSettings& job, bool whole_job);
// What the RT readiness check reads for this job: loop.cpu, its priority and memory locking,
// the tty names of the three serial devices, the root of [rtcheck]. Resolves device symlinks.
rt::ReadinessInputs readiness_inputs(const JobSettings& settings);
// The cycle's config as the job builds it (its period from the loop, the lidar's layers).
CycleConfig job_cycle_config(const JobSettings& settings);

// The exit report: the loop's figures (as --loop-only) plus devices, rings, writer, latencies.
nlohmann::ordered_json to_report_json(const JobResult& result);
// The run directory's totals for summary.json: bytes, MB per minute, records dropped, capped.
nlohmann::ordered_json to_run_json(const RunTotals& run, const std::string& dir);

}  // namespace fsae::car
