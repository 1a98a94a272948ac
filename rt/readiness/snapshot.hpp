#pragma once
// What the readiness check reads, read once: every file's text or the reason it could not be
// read, so the evaluation (items_*.cpp) is pure and a fixture tree stands for a whole PC.
// The process limits come from <root>/proc/self/limits and status: the kernel's own rendering
// of getrlimit(RLIMIT_RTPRIO / RLIMIT_MEMLOCK) and of the effective capabilities, so a fixture
// sets them like any other value.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "rt/readiness/readiness.hpp"

namespace fsae::rt::readiness {

struct FileText {
  std::string path;                 // as shown to the user: the root joined with the file
  std::optional<std::string> text;  // trimmed; nullopt when it could not be read
  std::string error;                // "<path>: missing" or "<path>: cannot read"
  [[nodiscard]] bool present() const noexcept { return text.has_value(); }
};

struct SerialFiles {
  std::string tty;
  FileText usb_serial_latency;  // /sys/bus/usb-serial/devices/<tty>/latency_timer
  FileText class_latency;       // /sys/class/tty/<tty>/device/latency_timer
  std::string class_path;       // /sys/class/tty/<tty>
  bool class_entry = false;     // the kernel knows the tty
};

struct SystemSnapshot {
  FileText realtime, version, cmdline;
  FileText isolated, nohz_full;
  FileText default_irq_affinity;
  std::string irq_dir, irq_dir_error;
  std::vector<std::pair<int, FileText>> irq_affinity;  // one per /proc/irq/<n>/
  std::string cpu_dir, cpu_dir_error;
  std::vector<int> cpus;                            // /sys/devices/system/cpu/cpu<n>
  std::vector<std::pair<int, FileText>> governors;  // the cpus that have cpufreq/
  FileText smt_active, loop_cpu_siblings;
  FileText thp, swaps, sched_rt_runtime, clocksource;
  FileText limits, status;
  std::vector<SerialFiles> serials;
};

[[nodiscard]] SystemSnapshot read_snapshot(const ReadinessInputs& inputs);

}  // namespace fsae::rt::readiness
