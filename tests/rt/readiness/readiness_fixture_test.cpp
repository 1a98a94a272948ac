// The readiness check on each fixture tree: the expected status of every item, written here
// again independently of the code (fixtures/README.md describes the trees).
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "rt/readiness/readiness.hpp"
#include "tests/rt/readiness/fixture_tree.hpp"

namespace {

using fsae::rt::ItemStatus;
using fsae::rt::ReadinessInputs;
using fsae::rt::ReadinessReport;
using fsae::rt::test::FixtureTree;
constexpr ItemStatus kOk = ItemStatus::ok, kWarn = ItemStatus::warn, kFail = ItemStatus::fail;

// The car's config as deployed on well_tuned: loop on CPU 3 at priority 80, the two FTDI
// adapters and the low-level board's CDC-ACM port.
ReadinessInputs car_inputs(const FixtureTree& tree) {
  ReadinessInputs in;
  in.root = tree.root();
  in.loop_cpu = 3;
  in.loop_priority = 80;
  in.lock_memory = true;
  in.serial_ttys = {"ttyUSB0", "ttyUSB1", "ttyACM0"};
  return in;
}

using Expected = std::map<std::string, ItemStatus>;

Expected all_ok() {
  return {{"preempt_rt", kOk},
          {"isolated_cpus", kOk},
          {"nohz_full", kOk},
          {"rcu_nocbs", kOk},
          {"irq_affinity", kOk},
          {"cpu_governor", kOk},
          {"smt", kOk},
          {"transparent_hugepages", kOk},
          {"swap", kOk},
          {"sched_rt_runtime_us", kOk},
          {"rlimit_rtprio", kOk},
          {"rlimit_memlock", kOk},
          {"latency_timer:ttyUSB0", kOk},
          {"latency_timer:ttyUSB1", kOk},
          {"latency_timer:ttyACM0", kOk},
          {"clocksource", kOk}};
}

Expected with(Expected e, const Expected& changes) {
  for (const auto& [name, status] : changes) e.at(name) = status;
  return e;
}

const char* word(ItemStatus s) {
  return s == kOk ? "ok" : s == kWarn ? "warn" : "FAIL";
}

void expect_items(const ReadinessReport& report, const Expected& expected) {
  ASSERT_EQ(report.items.size(), expected.size()) << fsae::rt::format_report_text(report);
  for (const auto& item : report.items) {
    const auto it = expected.find(item.name);
    ASSERT_NE(it, expected.end()) << "unexpected item " << item.name;
    EXPECT_EQ(word(item.status), std::string(word(it->second))) << item.name << ": " << item.detail;
    EXPECT_FALSE(item.detail.empty()) << item.name;
    EXPECT_EQ(item.fix.empty(), item.status == kOk) << item.name << " fix: " << item.fix;
  }
  bool ready = true;
  for (const auto& [name, status] : expected) ready = ready && status != kFail;
  EXPECT_EQ(report.ready(), ready);
}

const fsae::rt::ReadinessItem& item(const ReadinessReport& r, const std::string& name) {
  for (const auto& i : r.items) {
    if (i.name == name) return i;
  }
  throw std::out_of_range("no item " + name);
}

TEST(Readiness, AWellTunedRtPcIsReady) {
  const FixtureTree tree("well_tuned");
  const ReadinessReport r = fsae::rt::check_readiness(car_inputs(tree));
  expect_items(r, all_ok());
  EXPECT_NE(item(r, "preempt_rt").detail.find("6.1.0-28-rt-amd64"), std::string::npos);
  EXPECT_NE(item(r, "preempt_rt").detail.find("PREEMPT_RT"), std::string::npos);
  EXPECT_EQ(fsae::rt::verdict_line(r), "RT readiness: ready");
}

TEST(Readiness, MainlinePreemptRtWithoutTheSysfsFileIsRecognised) {
  // Mainline's PREEMPT_RT (6.12 on) has no /sys/kernel/realtime: uname -v alone says it.
  const FixtureTree tree("well_tuned");
  tree.remove("sys/kernel/realtime");
  tree.write("proc/version",
             "Linux version 6.12.9-rt (b@h) (gcc 14.2.0) #1 SMP PREEMPT_RT Sat Jan 11 2025");
  EXPECT_EQ(item(fsae::rt::check_readiness(car_inputs(tree)), "preempt_rt").status, kOk);
  tree.write("proc/version", "Linux version 6.12.9 (b@h) (gcc 14.2.0) #1 SMP PREEMPT_DYNAMIC");
  const auto i = item(fsae::rt::check_readiness(car_inputs(tree)), "preempt_rt");
  EXPECT_EQ(i.status, kFail);
  EXPECT_NE(i.detail.find("PREEMPT_DYNAMIC"), std::string::npos) << i.detail;
  EXPECT_NE(i.fix.find("linux-image-rt-amd64"), std::string::npos) << i.fix;
}

TEST(Readiness, ThisVmIsNotAnRtPcAndEveryReasonIsNamed) {
  const FixtureTree tree("this_vm");
  ReadinessInputs in = car_inputs(tree);
  in.loop_cpu = -1;  // the shipped config's default
  const ReadinessReport r = fsae::rt::check_readiness(in);
  // Root with every capability: the limits do not matter; no cpufreq in a VM: a warning.
  expect_items(r, with(all_ok(), {{"preempt_rt", kFail},
                                  {"isolated_cpus", kFail},
                                  {"nohz_full", kFail},
                                  {"rcu_nocbs", kFail},
                                  {"irq_affinity", kFail},
                                  {"cpu_governor", kWarn},
                                  {"sched_rt_runtime_us", kWarn},
                                  {"latency_timer:ttyUSB0", kFail},
                                  {"latency_timer:ttyUSB1", kFail},
                                  {"latency_timer:ttyACM0", kFail}}));
  EXPECT_EQ(fsae::rt::verdict_line(r),
            "RT readiness: not ready (failed: preempt_rt, isolated_cpus, nohz_full, rcu_nocbs, "
            "irq_affinity, latency_timer:ttyUSB0, latency_timer:ttyUSB1, latency_timer:ttyACM0; "
            "warnings: cpu_governor, sched_rt_runtime_us)");
  EXPECT_NE(item(r, "rlimit_rtprio").detail.find("CAP_SYS_NICE"), std::string::npos);
}

TEST(Readiness, ThisVmWithThePinnedLoopStillFailsOnIsolation) {
  const FixtureTree tree("this_vm");
  ReadinessInputs in = car_inputs(tree);
  in.loop_cpu = 1;
  const ReadinessReport r = fsae::rt::check_readiness(in);
  EXPECT_NE(item(r, "isolated_cpus").detail.find("CPU 1 is not one of them"), std::string::npos);
  // No nohz_full file at all: a kernel without CONFIG_NO_HZ_FULL, said so.
  EXPECT_NE(item(r, "nohz_full").detail.find("nohz_full: missing"), std::string::npos);
  EXPECT_NE(item(r, "irq_affinity").detail.find("may run on CPU 1"), std::string::npos);
  EXPECT_FALSE(r.ready());
}

TEST(Readiness, EveryMissingFileIsAFailedItemNamingItsPath) {
  const FixtureTree tree("broken_missing");
  const ReadinessReport r = fsae::rt::check_readiness(car_inputs(tree));
  Expected expected = all_ok();
  for (auto& [name, status] : expected) status = kFail;
  expect_items(r, expected);
  for (const auto& i : r.items) {
    EXPECT_NE(i.detail.find(tree.root().string()), std::string::npos) << i.name << ": " << i.detail;
    EXPECT_NE(i.detail.find("missing"), std::string::npos) << i.name << ": " << i.detail;
  }
  EXPECT_NE(item(r, "rlimit_rtprio").detail.find("proc/self/limits"), std::string::npos);
}

TEST(Readiness, GarbageInAFileIsAFailedItemQuotingIt) {
  const FixtureTree tree("broken_garbage");
  const ReadinessReport r = fsae::rt::check_readiness(car_inputs(tree));
  Expected expected = all_ok();
  for (auto& [name, status] : expected) status = kFail;
  expected.at("latency_timer:ttyUSB1") = kOk;  // only ttyUSB0's timer is garbage
  expected.at("latency_timer:ttyACM0") = kOk;
  expect_items(r, expected);
  const std::map<std::string, std::string> quoted = {{"preempt_rt", "'yes'"},
                                                     {"isolated_cpus", "'banana'"},
                                                     {"nohz_full", "'3-1'"},
                                                     {"rcu_nocbs", "rcu_nocbs=x"},
                                                     {"irq_affinity", "'zz'"},
                                                     {"smt", "'2'"},
                                                     {"transparent_hugepages", "'sometimes'"},
                                                     {"swap", "'garbage'"},
                                                     {"sched_rt_runtime_us", "'lots'"},
                                                     {"rlimit_rtprio", "not a limits table"},
                                                     {"rlimit_memlock", "not a limits table"},
                                                     {"latency_timer:ttyUSB0", "'fast'"},
                                                     {"clocksource", "''"},
                                                     {"cpu_governor", "cpu2"}};
  for (const auto& [name, text] : quoted) {
    EXPECT_NE(item(r, name).detail.find(text), std::string::npos)
        << name << ": " << item(r, name).detail;
  }
  EXPECT_NE(item(r, "irq_affinity").detail.find("proc/irq/9/smp_affinity_list: 'zero'"),
            std::string::npos)
      << item(r, "irq_affinity").detail;
}

TEST(Readiness, ALoopCpuThatIsNotIsolatedFailsIsolationTickAndRcu) {
  const FixtureTree tree("broken_loop_cpu_not_isolated");
  expect_items(
      fsae::rt::check_readiness(car_inputs(tree)),
      with(all_ok(), {{"isolated_cpus", kFail}, {"nohz_full", kFail}, {"rcu_nocbs", kFail}}));
}

TEST(Readiness, IrqsOnTheRtCpuAreNamed) {
  const FixtureTree tree("broken_irqs_on_rt_cpu");
  const ReadinessReport r = fsae::rt::check_readiness(car_inputs(tree));
  expect_items(r, with(all_ok(), {{"irq_affinity", kFail}}));
  EXPECT_NE(item(r, "irq_affinity").detail.find("IRQs 120,121 may run on CPU 3"), std::string::npos)
      << item(r, "irq_affinity").detail;
  EXPECT_NE(item(r, "irq_affinity").detail.find("default_smp_affinity 0-3"), std::string::npos);
  EXPECT_NE(item(r, "irq_affinity").fix.find("irqaffinity=0-2"), std::string::npos);
}

TEST(Readiness, ThpAlwaysSwapOnAndA16msLatencyTimerEachFailTheirItem) {
  const FixtureTree thp("broken_thp_always"), swap("broken_swap_on"), timer("broken_latency_16");
  expect_items(fsae::rt::check_readiness(car_inputs(thp)),
               with(all_ok(), {{"transparent_hugepages", kFail}}));
  const ReadinessReport s = fsae::rt::check_readiness(car_inputs(swap));
  expect_items(s, with(all_ok(), {{"swap", kFail}}));
  EXPECT_NE(item(s, "swap").detail.find("/dev/nvme0n1p3"), std::string::npos);
  const ReadinessReport t = fsae::rt::check_readiness(car_inputs(timer));
  expect_items(t, with(all_ok(), {{"latency_timer:ttyUSB1", kFail}}));
  EXPECT_NE(item(t, "latency_timer:ttyUSB1").detail.find("16 ms"), std::string::npos);
}

TEST(Readiness, AnSmtSiblingOutsideTheIsolationAndASlowGovernorFail) {
  const FixtureTree smt("broken_smt_sibling_busy"), governor("broken_powersave");
  const ReadinessReport s = fsae::rt::check_readiness(car_inputs(smt));
  expect_items(s, with(all_ok(), {{"smt", kFail}}));
  smt.write("sys/devices/system/cpu/isolated", "1,3");  // the sibling isolated too: fine
  EXPECT_EQ(item(fsae::rt::check_readiness(car_inputs(smt)), "smt").status, kOk);
  const ReadinessReport g = fsae::rt::check_readiness(car_inputs(governor));
  expect_items(g, with(all_ok(), {{"cpu_governor", kFail}}));
  EXPECT_NE(item(g, "cpu_governor").detail.find("cpu0 schedutil, cpu3 powersave"),
            std::string::npos)
      << item(g, "cpu_governor").detail;
}

}  // namespace
