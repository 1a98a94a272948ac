// Memory, scheduling, process limits and the serial adapters.
#include <algorithm>
#include <optional>

#include "rt/readiness/items.hpp"
#include "rt/readiness/parse.hpp"

namespace fsae::rt::readiness {

ReadinessItem make_item(std::string name, ItemStatus status, std::string detail, std::string fix) {
  ReadinessItem item;
  item.name = std::move(name);
  item.status = status;
  item.detail = std::move(detail);
  if (status != ItemStatus::ok) item.fix = std::move(fix);
  return item;
}

ReadinessItem unreadable(std::string name, const FileText& f, std::string fix) {
  return make_item(std::move(name), ItemStatus::fail, f.error, std::move(fix));
}

ReadinessItem garbage(std::string name, const FileText& f, const std::string& expected,
                      std::string fix) {
  return make_item(std::move(name), ItemStatus::fail,
                   f.path + ": '" + f.text.value_or("") + "' is not " + expected, std::move(fix));
}

ReadinessItem governor_item(const SystemSnapshot& s) {
  const std::string fix =
      "cpupower frequency-set -g performance (package linux-cpupower; or "
      "cpufreq.default_governor=performance on the kernel command line)";
  if (!s.cpu_dir_error.empty())
    return make_item("cpu_governor", ItemStatus::fail, s.cpu_dir_error, fix);
  if (s.cpus.empty()) {
    return make_item("cpu_governor", ItemStatus::fail, s.cpu_dir + ": no cpu<N> entries", fix);
  }
  if (s.governors.empty()) {
    return make_item("cpu_governor", ItemStatus::warn,
                     "warning: no cpufreq under " + s.cpu_dir +
                         "/cpu*/ (a VM, or firmware owns the clocks): nothing to set from Linux",
                     "set the firmware's power profile to maximum performance (no C-states "
                     "deeper than C1, turbo fixed)");
  }
  std::string slow;
  for (const auto& [cpu, file] : s.governors) {
    if (!file.present()) return unreadable("cpu_governor", file, fix);
    if (*file.text != "performance") {
      append_listed(slow, "cpu" + std::to_string(cpu) + " " + *file.text);
    }
  }
  if (!slow.empty()) {
    return make_item("cpu_governor", ItemStatus::fail, "scaling_governor not performance: " + slow,
                     fix);
  }
  return make_item("cpu_governor", ItemStatus::ok,
                   "performance on all " + std::to_string(s.governors.size()) + " CPUs");
}

ReadinessItem thp_item(const SystemSnapshot& s) {
  const std::string fix =
      "transparent_hugepage=madvise on the kernel command line (now: echo madvise > "
      "/sys/kernel/mm/transparent_hugepage/enabled)";
  if (!s.thp.present()) return unreadable("transparent_hugepages", s.thp, fix);
  const auto choice = bracketed_choice(*s.thp.text);
  if (!choice || (*choice != "always" && *choice != "madvise" && *choice != "never")) {
    return garbage("transparent_hugepages", s.thp,
                   "'always [madvise] never' with one choice in brackets", fix);
  }
  // With "always" a page fault may stall on compaction and khugepaged rewrites mappings
  // under the running loop.
  if (*choice == "always") {
    return make_item("transparent_hugepages", ItemStatus::fail,
                     "transparent huge pages: always (never or madvise wanted)", fix);
  }
  return make_item("transparent_hugepages", ItemStatus::ok, "transparent huge pages: " + *choice);
}

ReadinessItem swap_item(const SystemSnapshot& s) {
  const std::string fix = "swapoff -a, and remove the swap lines from /etc/fstab";
  if (!s.swaps.present()) return unreadable("swap", s.swaps, fix);
  const std::string& text = *s.swaps.text;
  if (text.rfind("Filename", 0) != 0) {
    return garbage("swap", s.swaps, "the kernel's table (header 'Filename Type Size ...')", fix);
  }
  std::string devices;
  std::size_t at = text.find('\n');
  while (at != std::string::npos) {
    const std::size_t next = text.find('\n', at + 1);
    const std::string line(trim(
        std::string_view(text).substr(at + 1, next == std::string::npos ? next : next - at - 1)));
    if (!line.empty()) append_listed(devices, line.substr(0, line.find_first_of(" \t")));
    at = next;
  }
  // mlockall keeps our pages in, but any other process swapping competes for the disk and
  // the memory reclaim work runs on whatever CPU faults.
  if (!devices.empty()) {
    return make_item("swap", ItemStatus::fail, "swap on: " + devices, fix);
  }
  return make_item("swap", ItemStatus::ok, "no swap (" + s.swaps.path + " lists none)");
}

ReadinessItem sched_rt_runtime_item(const SystemSnapshot& s) {
  const std::string fix =
      "sysctl -w kernel.sched_rt_runtime_us=-1, and kernel.sched_rt_runtime_us = -1 in "
      "/etc/sysctl.d/90-fsae-rt.conf";
  if (!s.sched_rt_runtime.present())
    return unreadable("sched_rt_runtime_us", s.sched_rt_runtime, fix);
  const auto us = parse_integer(*s.sched_rt_runtime.text);
  if (!us || *us < -1)
    return garbage("sched_rt_runtime_us", s.sched_rt_runtime, "-1 or a count of us", fix);
  if (*us == -1)
    return make_item("sched_rt_runtime_us", ItemStatus::ok,
                     "sched_rt_runtime_us -1 (no RT throttling)");
  return make_item("sched_rt_runtime_us", ItemStatus::warn,
                   "warning: sched_rt_runtime_us " + std::to_string(*us) +
                       ": RT threads are throttled after that much of each sched_rt_period_us "
                       "(only a runaway RT thread reaches it)",
                   fix);
}

namespace {

// One row of the limits table and one capability bit, or the failed item saying why not.
struct LimitRead {
  std::optional<ReadinessItem> failed;
  std::int64_t soft = 0;  // -1 = unlimited
  bool capability = false;
};

LimitRead read_limit(const std::string& name, const SystemSnapshot& s, const std::string& row,
                     int capability_bit, const std::string& fix) {
  LimitRead r;
  if (!s.limits.present()) {
    r.failed = unreadable(name, s.limits, fix);
    return r;
  }
  const auto soft = soft_limit(*s.limits.text, row);
  if (!soft) {
    r.failed = garbage(name, s.limits, "a limits table with '" + row + "'", fix);
    return r;
  }
  r.soft = *soft;
  const auto caps = s.status.present() ? effective_capabilities(*s.status.text) : std::nullopt;
  r.capability = caps && ((*caps >> capability_bit) & 1U);
  return r;
}

}  // namespace

ReadinessItem rtprio_item(const SystemSnapshot& s, int loop_priority) {
  const std::string name = "rlimit_rtprio";
  const std::string fix = "LimitRTPRIO=" + std::to_string(std::max(loop_priority, 1)) +
                          " or more in the unit (or AmbientCapabilities=CAP_SYS_NICE)";
  if (loop_priority == 0) {
    return make_item(name, ItemStatus::ok, "loop.fifo_priority is 0: the loop runs SCHED_OTHER");
  }
  const LimitRead limit = read_limit(name, s, "Max realtime priority", kCapSysNice, fix);
  if (limit.failed) return *limit.failed;
  const std::string read =
      "RLIMIT_RTPRIO " + (limit.soft < 0 ? std::string("unlimited") : std::to_string(limit.soft));
  if (limit.capability) {
    return make_item(name, ItemStatus::ok, read + ", CAP_SYS_NICE held: any priority");
  }
  const std::string priority = "loop.fifo_priority " + std::to_string(loop_priority);
  if (limit.soft < 0 || limit.soft >= loop_priority) {
    return make_item(name, ItemStatus::ok, read + " allows " + priority);
  }
  return make_item(name, ItemStatus::fail, read + " < " + priority + " (no CAP_SYS_NICE)", fix);
}

ReadinessItem memlock_item(const SystemSnapshot& s, bool lock_memory) {
  const std::string name = "rlimit_memlock";
  const std::string fix = "LimitMEMLOCK=infinity in the unit (or AmbientCapabilities=CAP_IPC_LOCK)";
  if (!lock_memory) {
    return make_item(name, ItemStatus::fail,
                     "loop.lock_memory is false: the loop's pages may be paged out and fault "
                     "back in",
                     "--set loop.lock_memory=true (the default)");
  }
  const LimitRead limit = read_limit(name, s, "Max locked memory", kCapIpcLock, fix);
  if (limit.failed) return *limit.failed;
  const std::string read = "RLIMIT_MEMLOCK " + (limit.soft < 0 ? std::string("unlimited")
                                                               : std::to_string(limit.soft) + " B");
  if (limit.capability) {
    return make_item(name, ItemStatus::ok, read + ", CAP_IPC_LOCK held: no limit applies");
  }
  if (limit.soft < 0) return make_item(name, ItemStatus::ok, read);
  // mlockall(MCL_CURRENT | MCL_FUTURE) counts every mapping the process ever makes (thread
  // stacks, rings, the segments), so any finite limit fails at start-up or at a later mmap.
  return make_item(name, ItemStatus::fail,
                   read + " (unlimited wanted: mlockall locks every later mapping too)", fix);
}

ReadinessItem latency_timer_item(const SerialFiles& f) {
  const std::string name = "latency_timer:" + f.tty;
  const FileText& file = f.usb_serial_latency.present() ? f.usb_serial_latency : f.class_latency;
  const std::string fix = "echo 1 > " + (file.present() ? file.path : f.usb_serial_latency.path) +
                          " (the udev rule sets it when the adapter is plugged in)";
  if (file.present()) {
    const auto ms = parse_integer(*file.text);
    if (!ms || *ms < 0 || *ms > 255) return garbage(name, file, "a latency in ms (0-255)", fix);
    // An FTDI chip holds a partly filled buffer this long before sending it: every message
    // shorter than 62 bytes waits up to the timer (16 ms by default).
    if (*ms > 1) {
      return make_item(name, ItemStatus::fail,
                       "latency_timer " + std::to_string(*ms) + " ms (1 wanted) in " + file.path,
                       fix);
    }
    return make_item(name, ItemStatus::ok, "latency_timer " + std::to_string(*ms) + " ms");
  }
  if (f.tty.rfind("pts/", 0) == 0) {
    return make_item(name, ItemStatus::ok, "pseudo-terminal (the simulator): no latency timer");
  }
  if (f.class_entry) {
    return make_item(name, ItemStatus::ok,
                     "not an FTDI adapter (" + f.class_path +
                         " has no device/latency_timer): its "
                         "driver holds no data back");
  }
  return make_item(name, ItemStatus::fail, f.class_path + ": missing (the device is not present)",
                   "plug the device in, or correct its path in the config");
}

}  // namespace fsae::rt::readiness
