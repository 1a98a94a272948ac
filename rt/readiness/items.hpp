#pragma once
// The items of the readiness check, one function each. Pure: they read only the snapshot.

#include <vector>

#include "rt/readiness/readiness.hpp"
#include "rt/readiness/snapshot.hpp"

namespace fsae::rt::readiness {

// items_kernel.cpp: the kernel and its command line.
ReadinessItem preempt_rt_item(const SystemSnapshot& s);
ReadinessItem isolated_cpus_item(const SystemSnapshot& s, int loop_cpu);
ReadinessItem nohz_full_item(const SystemSnapshot& s, int loop_cpu);
ReadinessItem rcu_nocbs_item(const SystemSnapshot& s, int loop_cpu);
ReadinessItem irq_affinity_item(const SystemSnapshot& s, int loop_cpu);
ReadinessItem smt_item(const SystemSnapshot& s, int loop_cpu);
ReadinessItem clocksource_item(const SystemSnapshot& s);

// items_system.cpp: memory, scheduling, limits and devices.
ReadinessItem governor_item(const SystemSnapshot& s);
ReadinessItem thp_item(const SystemSnapshot& s);
ReadinessItem swap_item(const SystemSnapshot& s);
ReadinessItem sched_rt_runtime_item(const SystemSnapshot& s);
ReadinessItem rtprio_item(const SystemSnapshot& s, int loop_priority);
ReadinessItem memlock_item(const SystemSnapshot& s, bool lock_memory);
ReadinessItem latency_timer_item(const SerialFiles& f);

// A failed item whose file could not be read or parsed: the detail names the path.
ReadinessItem unreadable(std::string name, const FileText& f, std::string fix);
ReadinessItem garbage(std::string name, const FileText& f, const std::string& expected,
                      std::string fix);
ReadinessItem make_item(std::string name, ItemStatus status, std::string detail,
                        std::string fix = "");

}  // namespace fsae::rt::readiness
