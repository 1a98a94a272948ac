#pragma once
// Is this PC ready for real-time work? One item per kernel or process setting the loop's
// latency depends on, read from proc/ and sys/ under a root directory ("/" on the car; a
// fixture tree in tests), each with what was read and the exact fix; then one verdict.
// Host-side only: reads files and allocates, so call it at start-up, never from the loop.
//
// Warnings (status warn, ok in the JSON, they do not fail the verdict): no cpufreq at all (a
// VM, or firmware that owns the clocks: nothing to set from Linux) and sched_rt_runtime_us
// other than -1 (RT throttling only acts on an RT thread that spins for 95 % of a second,
// which the deadline supervision catches first). Every other item fails the verdict.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace fsae::rt {

enum class ItemStatus { ok, warn, fail };

struct ReadinessItem {
  std::string name;  // "preempt_rt", "isolated_cpus", ..., "latency_timer:ttyUSB0"
  ItemStatus status = ItemStatus::fail;
  std::string detail;  // what was read, with the path where it matters
  std::string fix;     // the command or kernel parameter; "" when ok
  [[nodiscard]] bool ok() const noexcept { return status != ItemStatus::fail; }
};

struct ReadinessReport {
  std::vector<ReadinessItem> items;
  [[nodiscard]] bool ready() const noexcept;
  [[nodiscard]] std::vector<std::string> failed_names() const;
  [[nodiscard]] std::vector<std::string> warning_names() const;
};

struct ReadinessInputs {
  std::filesystem::path root = "/";
  int loop_cpu = -1;        // loop.cpu; -1 = not pinned
  int loop_priority = 0;    // loop.fifo_priority; 0 = SCHED_OTHER
  bool lock_memory = true;  // loop.lock_memory: mlockall wants RLIMIT_MEMLOCK unlimited
  std::vector<std::string> serial_ttys;  // tty names under /dev: "ttyUSB0", "pts/3"
};

// Reads everything under inputs.root (never throws on a missing or unreadable file: that is
// an item with ok=false naming the path) and evaluates every item.
[[nodiscard]] ReadinessReport check_readiness(const ReadinessInputs& inputs);

// The tty name of a configured device path: the symlink followed when it exists on this
// machine (/dev/fsae-gps -> ttyUSB0), the path below /dev otherwise ("/dev/ttyUSB1" ->
// "ttyUSB1"). Reads the file system.
[[nodiscard]] std::string tty_name_of(const std::string& device_path);

// One line per item ("ok  ", "FAIL", "warn", name, detail; the fix on the next line for warn
// and FAIL), then "verdict: ready" or "verdict: not ready (failed: a, b)".
[[nodiscard]] std::string format_report_text(const ReadinessReport& report);
// {"verdict":"ready"|"not_ready","items":[{"name","ok","detail","fix"}]}, one line.
[[nodiscard]] std::string format_report_json(const ReadinessReport& report);
// "RT readiness: ready" or "RT readiness: not ready (failed: a, b; warnings: c)".
[[nodiscard]] std::string verdict_line(const ReadinessReport& report);

}  // namespace fsae::rt
