#include "rt/readiness/snapshot.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <system_error>

#include "rt/readiness/parse.hpp"

namespace fsae::rt::readiness {
namespace fs = std::filesystem;
namespace {

FileText read_text(const fs::path& root, const std::string& relative) {
  FileText f;
  const fs::path path = root / relative;
  f.path = path.string();
  std::error_code ec;
  if (!fs::exists(path, ec)) {
    f.error = f.path + ": missing";
    return f;
  }
  std::ifstream in(path);
  std::ostringstream text;
  if (in) text << in.rdbuf();
  if (!in && !in.eof()) {
    f.error = f.path + ": cannot read (" + std::strerror(errno) + ")";
    return f;
  }
  f.text = std::string(trim(text.str()));
  return f;
}

// The numbered entries of a directory ("cpu12" with prefix "cpu", "35" with prefix ""),
// sorted; sets `error` when the directory cannot be listed.
std::vector<int> numbered_entries(const fs::path& dir, const std::string& prefix,
                                  std::string& error) {
  std::vector<int> numbers;
  std::error_code ec;
  fs::directory_iterator it(dir, ec);
  if (ec) {
    error = dir.string() + ": " +
            (ec == std::errc::no_such_file_or_directory ? std::string("missing")
                                                        : "cannot list (" + ec.message() + ")");
    return numbers;
  }
  for (const auto& entry : it) {
    const std::string name = entry.path().filename().string();
    if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) continue;
    const auto n = parse_integer(std::string_view(name).substr(prefix.size()));
    if (n && *n >= 0 && *n <= 1'000'000) {
      numbers.push_back(static_cast<int>(*n));
    }
  }
  std::sort(numbers.begin(), numbers.end());
  return numbers;
}

}  // namespace

SystemSnapshot read_snapshot(const ReadinessInputs& in) {
  const fs::path& r = in.root;
  SystemSnapshot s;
  s.realtime = read_text(r, "sys/kernel/realtime");
  s.version = read_text(r, "proc/version");
  s.cmdline = read_text(r, "proc/cmdline");
  s.isolated = read_text(r, "sys/devices/system/cpu/isolated");
  s.nohz_full = read_text(r, "sys/devices/system/cpu/nohz_full");
  s.default_irq_affinity = read_text(r, "proc/irq/default_smp_affinity");
  s.irq_dir = (r / "proc/irq").string();
  for (const int irq : numbered_entries(r / "proc/irq", "", s.irq_dir_error)) {
    s.irq_affinity.emplace_back(
        irq, read_text(r, "proc/irq/" + std::to_string(irq) + "/smp_affinity_list"));
  }
  s.cpu_dir = (r / "sys/devices/system/cpu").string();
  s.cpus = numbered_entries(r / "sys/devices/system/cpu", "cpu", s.cpu_dir_error);
  for (const int cpu : s.cpus) {
    const std::string dir = "sys/devices/system/cpu/cpu" + std::to_string(cpu) + "/cpufreq";
    std::error_code ec;
    if (fs::exists(r / dir, ec))
      s.governors.emplace_back(cpu, read_text(r, dir + "/scaling_governor"));
  }
  s.smt_active = read_text(r, "sys/devices/system/cpu/smt/active");
  if (in.loop_cpu >= 0) {
    s.loop_cpu_siblings = read_text(r, "sys/devices/system/cpu/cpu" + std::to_string(in.loop_cpu) +
                                           "/topology/thread_siblings_list");
  }
  s.thp = read_text(r, "sys/kernel/mm/transparent_hugepage/enabled");
  s.swaps = read_text(r, "proc/swaps");
  s.sched_rt_runtime = read_text(r, "proc/sys/kernel/sched_rt_runtime_us");
  s.clocksource = read_text(r, "sys/devices/system/clocksource/clocksource0/current_clocksource");
  s.limits = read_text(r, "proc/self/limits");
  s.status = read_text(r, "proc/self/status");
  for (const std::string& tty : in.serial_ttys) {
    SerialFiles f;
    f.tty = tty;
    f.usb_serial_latency = read_text(r, "sys/bus/usb-serial/devices/" + tty + "/latency_timer");
    f.class_latency = read_text(r, "sys/class/tty/" + tty + "/device/latency_timer");
    f.class_path = (r / "sys/class/tty" / tty).string();
    std::error_code ec;
    f.class_entry = fs::exists(r / "sys/class/tty" / tty, ec);
    s.serials.push_back(std::move(f));
  }
  return s;
}

}  // namespace fsae::rt::readiness
