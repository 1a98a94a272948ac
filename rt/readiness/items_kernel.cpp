// The kernel's items: PREEMPT_RT, CPU isolation, tick and RCU offload, IRQ placement, SMT and
// the clocksource. The fixes are kernel parameters because each of these is set at boot.
#include <sstream>

#include "rt/readiness/items.hpp"
#include "rt/readiness/parse.hpp"

namespace fsae::rt::readiness {
namespace {

std::string boot_fix(const std::string& param) {
  return "add " + param + " to GRUB_CMDLINE_LINUX in /etc/default/grub, run update-grub and reboot";
}

std::string cpu_text(int loop_cpu) {
  return loop_cpu >= 0 ? std::to_string(loop_cpu) : std::string("N");
}

// The item every per-CPU check gives when the loop has no CPU of its own to check.
ReadinessItem unpinned(std::string name, const std::string& what) {
  return make_item(std::move(name), ItemStatus::fail,
                   "loop.cpu is -1 (the loop is not pinned), so no CPU is kept free of " + what,
                   "set loop.cpu to an isolated CPU (e.g. --set loop.cpu=3) in the car's config");
}

// Whether the loop's CPU is in `cpus` (what `read` describes): the item of isolated_cpus,
// nohz_full and rcu_nocbs. `yes` and `no` finish the sentence "the loop's CPU N ...".
ReadinessItem loop_cpu_in(std::string name, const std::string& read, const CpuSet& cpus,
                          int loop_cpu, const std::string& fix, const std::string& yes,
                          const std::string& no) {
  if (loop_cpu < 0) {
    return make_item(std::move(name), ItemStatus::fail,
                     read + "; loop.cpu is -1 (the loop is not pinned)",
                     cpus.empty() ? fix + "; set loop.cpu to that CPU"
                                  : "set loop.cpu to one of " + format_cpu_list(cpus));
  }
  const std::string cpu = "; the loop's CPU " + std::to_string(loop_cpu) + " ";
  if (cpus.count(loop_cpu) == 0) {
    return make_item(std::move(name), ItemStatus::fail, read + cpu + no, fix);
  }
  return make_item(std::move(name), ItemStatus::ok, read + cpu + yes);
}

// The words of /proc/version after the compiler: "#1 SMP PREEMPT_RT Debian 6.1.115-1 ...".
std::string build_words(const std::string& version) {
  const auto hash = version.find('#');
  return hash == std::string::npos ? version : version.substr(hash);
}

std::string kernel_release(const std::string& version) {
  std::istringstream words(version);
  std::string linux_word, version_word, release;
  words >> linux_word >> version_word >> release;
  return release.empty() ? std::string("(unknown release)") : release;
}

bool has_word(const std::string& text, const std::string& word) {
  std::istringstream words(text);
  for (std::string w; words >> w;) {
    if (w == word) return true;
  }
  return false;
}

}  // namespace

ReadinessItem preempt_rt_item(const SystemSnapshot& s) {
  const std::string fix =
      "apt install linux-image-rt-amd64 and reboot into it (uname -v then shows PREEMPT_RT)";
  std::string kernel = "kernel (unknown: " + s.version.error + ")";
  bool rt_in_version = false;
  if (s.version.present()) {
    kernel = "kernel " + kernel_release(*s.version.text) + ", " + build_words(*s.version.text);
    rt_in_version = has_word(*s.version.text, "PREEMPT_RT");
  }
  // The RT patch set adds /sys/kernel/realtime (always "1"); mainline's own PREEMPT_RT (6.12 on)
  // has no such file, and only the build words of uname -v say PREEMPT_RT.
  if (s.realtime.present()) {
    if (*s.realtime.text != "1") return garbage("preempt_rt", s.realtime, "1", fix);
    return make_item("preempt_rt", ItemStatus::ok, kernel + " (" + s.realtime.path + " = 1)");
  }
  if (rt_in_version) {
    return make_item("preempt_rt", ItemStatus::ok, kernel + " (" + s.version.path + ")");
  }
  if (!s.version.present()) return unreadable("preempt_rt", s.version, fix);
  return make_item("preempt_rt", ItemStatus::fail,
                   kernel + ": not PREEMPT_RT (no " + s.realtime.path + ")", fix);
}

ReadinessItem isolated_cpus_item(const SystemSnapshot& s, int loop_cpu) {
  const std::string fix = boot_fix("isolcpus=managed_irq,domain," + cpu_text(loop_cpu));
  if (!s.isolated.present()) return unreadable("isolated_cpus", s.isolated, fix);
  const auto isolated = parse_cpu_list(*s.isolated.text);
  if (!isolated) return garbage("isolated_cpus", s.isolated, "a CPU list", fix);
  return loop_cpu_in("isolated_cpus", "isolated CPUs " + format_cpu_list(*isolated), *isolated,
                     loop_cpu, fix, "is one of them", "is not one of them");
}

ReadinessItem nohz_full_item(const SystemSnapshot& s, int loop_cpu) {
  const std::string fix = boot_fix("nohz_full=" + cpu_text(loop_cpu));
  std::string from_cmdline = "none";
  if (s.cmdline.present()) {
    from_cmdline = cmdline_value(*s.cmdline.text, "nohz_full").value_or("none");
  }
  // The sysfs file is what the kernel accepted; the command line alone may have been rejected.
  if (!s.nohz_full.present()) {
    ReadinessItem item = unreadable("nohz_full", s.nohz_full, fix);
    item.detail += " (a kernel without CONFIG_NO_HZ_FULL); command line nohz_full=" + from_cmdline;
    return item;
  }
  const auto cpus = parse_cpu_list(*s.nohz_full.text);
  if (!cpus) return garbage("nohz_full", s.nohz_full, "a CPU list or (null)", fix);
  return loop_cpu_in("nohz_full", "nohz_full CPUs " + format_cpu_list(*cpus), *cpus, loop_cpu, fix,
                     "runs tickless", "still takes the tick");
}

ReadinessItem rcu_nocbs_item(const SystemSnapshot& s, int loop_cpu) {
  const std::string fix = boot_fix("rcu_nocbs=" + cpu_text(loop_cpu));
  if (!s.cmdline.present()) return unreadable("rcu_nocbs", s.cmdline, fix);
  CpuSet offloaded;
  std::string read = "rcu_nocbs=";
  if (const auto value = cmdline_value(*s.cmdline.text, "rcu_nocbs")) {
    const auto cpus = parse_cpu_list(*value);
    if (!cpus) return garbage("rcu_nocbs", s.cmdline, "rcu_nocbs=<CPU list>", fix);
    offloaded = *cpus;
    read += *value;
  } else {
    read += "(not given)";
  }
  // The kernel offloads the callbacks of every nohz_full CPU too (rcu_init_nohz()).
  if (s.nohz_full.present()) {
    if (const auto tickless = parse_cpu_list(*s.nohz_full.text)) {
      if (!tickless->empty()) read += ", nohz_full " + format_cpu_list(*tickless);
      offloaded.insert(tickless->begin(), tickless->end());
    }
  }
  read += " in " + s.cmdline.path;
  return loop_cpu_in("rcu_nocbs", read, offloaded, loop_cpu, fix, "has its RCU callbacks offloaded",
                     "runs RCU callbacks");
}

ReadinessItem irq_affinity_item(const SystemSnapshot& s, int loop_cpu) {
  CpuSet others(s.cpus.begin(), s.cpus.end());
  others.erase(loop_cpu);
  const std::string rest = others.empty() ? std::string("0") : format_cpu_list(others);
  const std::string fix =
      boot_fix("irqaffinity=" + rest) + "; for IRQs already placed: echo " + rest +
      " > /proc/irq/<n>/smp_affinity_list; with irqbalance, IRQBALANCE_BANNED_CPULIST=" +
      cpu_text(loop_cpu) + " in /etc/default/irqbalance";
  if (loop_cpu < 0) return unpinned("irq_affinity", "interrupts");
  if (!s.irq_dir_error.empty()) {
    return make_item("irq_affinity", ItemStatus::fail, s.irq_dir_error, fix);
  }
  std::vector<std::string> problems;
  std::string on_rt_cpu;
  for (const auto& [irq, file] : s.irq_affinity) {
    const auto cpus = file.present() ? parse_cpu_list(*file.text) : std::nullopt;
    if (!file.present()) {
      problems.push_back(file.error);
    } else if (!cpus) {
      problems.push_back(file.path + ": '" + *file.text + "' is not a CPU list");
    } else if (cpus->count(loop_cpu) != 0) {
      append_listed(on_rt_cpu, std::to_string(irq), ",");
    }
  }
  const std::string cpu = std::to_string(loop_cpu);
  if (!s.default_irq_affinity.present()) {
    problems.push_back(s.default_irq_affinity.error);
  } else if (const auto mask = parse_cpu_mask(*s.default_irq_affinity.text); !mask) {
    problems.push_back(s.default_irq_affinity.path + ": '" + *s.default_irq_affinity.text +
                       "' is not a hex CPU mask");
  } else if (mask->count(loop_cpu) != 0) {
    problems.push_back("new IRQs may land on CPU " + cpu + " (default_smp_affinity " +
                       format_cpu_list(*mask) + ")");
  }
  if (!on_rt_cpu.empty())
    problems.insert(problems.begin(), "IRQs " + on_rt_cpu + " may run on CPU " + cpu);
  if (problems.empty()) {
    return make_item("irq_affinity", ItemStatus::ok,
                     std::to_string(s.irq_affinity.size()) + " IRQs in " + s.irq_dir +
                         " and the default affinity keep off CPU " + cpu);
  }
  std::string detail;
  for (const std::string& p : problems) append_listed(detail, p, "; ");
  return make_item("irq_affinity", ItemStatus::fail, detail, fix);
}

ReadinessItem smt_item(const SystemSnapshot& s, int loop_cpu) {
  const std::string fix = boot_fix("nosmt") + " (or turn Hyper-Threading off in the firmware)";
  if (!s.smt_active.present()) return unreadable("smt", s.smt_active, fix);
  if (*s.smt_active.text == "0")
    return make_item("smt", ItemStatus::ok, "SMT off (" + s.smt_active.path + " = 0)");
  if (*s.smt_active.text != "1") return garbage("smt", s.smt_active, "0 or 1", fix);
  if (loop_cpu < 0) return unpinned("smt", "a sibling thread sharing its core");
  // A sibling shares the core's caches and execution units: it is harmless only when it is
  // isolated too, so nothing but the loop can run there.
  if (!s.loop_cpu_siblings.present()) return unreadable("smt", s.loop_cpu_siblings, fix);
  const auto siblings = parse_cpu_list(*s.loop_cpu_siblings.text);
  if (!siblings) return garbage("smt", s.loop_cpu_siblings, "a CPU list", fix);
  const auto isolated = s.isolated.present() ? parse_cpu_list(*s.isolated.text) : std::nullopt;
  CpuSet busy;
  for (const int c : *siblings) {
    if (c != loop_cpu && (!isolated || isolated->count(c) == 0)) busy.insert(c);
  }
  const std::string read = "SMT on; the loop's CPU " + std::to_string(loop_cpu) +
                           " shares its core with " + format_cpu_list(*siblings);
  if (busy.empty()) return make_item("smt", ItemStatus::ok, read + " (all isolated)");
  return make_item("smt", ItemStatus::fail, read + ": " + format_cpu_list(busy) + " not isolated",
                   fix + ", or isolate the sibling " + format_cpu_list(busy) + " as well");
}

ReadinessItem clocksource_item(const SystemSnapshot& s) {
  const std::string fix =
      boot_fix("clocksource=tsc") + " (when /proc/cpuinfo lists constant_tsc and nonstop_tsc)";
  if (!s.clocksource.present()) return unreadable("clocksource", s.clocksource, fix);
  if (s.clocksource.text->empty())
    return garbage("clocksource", s.clocksource, "a clocksource name", fix);
  if (*s.clocksource.text == "tsc") {
    return make_item("clocksource", ItemStatus::ok, "clocksource tsc");
  }
  // hpet and acpi_pm are read through the bus: each clock_gettime costs a microsecond or more.
  return make_item("clocksource", ItemStatus::fail,
                   "clocksource " + *s.clocksource.text + " (tsc wanted: others are slow to read)",
                   fix);
}

}  // namespace fsae::rt::readiness
