// The boundaries of each limit, just under and just over, with the limits written again here:
// the latency timer (1 ms), RLIMIT_RTPRIO against loop.fifo_priority, RLIMIT_MEMLOCK
// (unlimited), sched_rt_runtime_us (-1); then the parsers and the JSON shape.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "rt/readiness/parse.hpp"
#include "rt/readiness/readiness.hpp"
#include "tests/rt/readiness/fixture_tree.hpp"

namespace {

using fsae::rt::ItemStatus;
using fsae::rt::test::FixtureTree;

fsae::rt::ReadinessItem item_of(const FixtureTree& tree, const std::string& name,
                                int priority = 80) {
  fsae::rt::ReadinessInputs in;
  in.root = tree.root();
  in.loop_cpu = 3;
  in.loop_priority = priority;
  in.serial_ttys = {"ttyUSB0"};
  for (const auto& i : fsae::rt::check_readiness(in).items) {
    if (i.name == name) return i;
  }
  throw std::out_of_range("no item " + name);
}

std::string limits_table(const std::string& memlock, const std::string& rtprio) {
  return "Limit                     Soft Limit           Hard Limit           Units\n"
         "Max locked memory         " +
         memlock +
         "              unlimited            bytes\n"
         "Max realtime priority     " +
         rtprio + "                   99\n";
}

TEST(ReadinessLimits, TheLatencyTimerIsOkUpTo1msOnly) {
  const FixtureTree tree("well_tuned");
  const std::string file = "sys/bus/usb-serial/devices/ttyUSB0/latency_timer";
  const std::pair<const char*, ItemStatus> cases[] = {
      {"0", ItemStatus::ok},    {"1", ItemStatus::ok},     {"2", ItemStatus::fail},
      {"16", ItemStatus::fail}, {"255", ItemStatus::fail}, {"256", ItemStatus::fail},
      {"-1", ItemStatus::fail}};
  for (const auto& [value, status] : cases) {
    tree.write(file, value);
    EXPECT_EQ(item_of(tree, "latency_timer:ttyUSB0").status, status) << value;
  }
  // Not under usb-serial: the tty's own device link is the other place the FTDI driver shows it.
  tree.remove("sys/bus/usb-serial/devices/ttyUSB0");
  tree.write("sys/class/tty/ttyUSB0/device/latency_timer", "16");
  EXPECT_EQ(item_of(tree, "latency_timer:ttyUSB0").status, ItemStatus::fail);
  tree.remove("sys/class/tty/ttyUSB0/device");  // a tty without the file: not FTDI, ok
  const auto plain = item_of(tree, "latency_timer:ttyUSB0");
  EXPECT_EQ(plain.status, ItemStatus::ok);
  EXPECT_NE(plain.detail.find("not an FTDI adapter"), std::string::npos) << plain.detail;
}

TEST(ReadinessLimits, RtprioMustReachTheLoopPriorityUnlessCapSysNiceIsHeld) {
  const FixtureTree tree("well_tuned");
  tree.write("proc/self/limits", limits_table("unlimited", "79"));
  EXPECT_EQ(item_of(tree, "rlimit_rtprio", 80).status, ItemStatus::fail);
  EXPECT_EQ(item_of(tree, "rlimit_rtprio", 79).status, ItemStatus::ok);
  EXPECT_EQ(item_of(tree, "rlimit_rtprio", 0).status, ItemStatus::ok);  // SCHED_OTHER
  tree.write("proc/self/limits", limits_table("unlimited", "80"));
  EXPECT_EQ(item_of(tree, "rlimit_rtprio", 80).status, ItemStatus::ok);
  tree.write("proc/self/limits", limits_table("unlimited", "0"));
  tree.write("proc/self/status", "CapEff:\t0000000000800000");  // bit 23 only
  EXPECT_EQ(item_of(tree, "rlimit_rtprio", 80).status, ItemStatus::ok);
  tree.write("proc/self/status", "CapEff:\t0000000000400000");  // bit 22: not it
  EXPECT_EQ(item_of(tree, "rlimit_rtprio", 80).status, ItemStatus::fail);
}

TEST(ReadinessLimits, MemlockMustBeUnlimitedUnlessCapIpcLockIsHeld) {
  const FixtureTree tree("well_tuned");
  tree.write("proc/self/limits", limits_table("8388608", "90"));
  EXPECT_EQ(item_of(tree, "rlimit_memlock").status, ItemStatus::fail);
  tree.write("proc/self/status", "CapEff:\t0000000000004000");  // bit 14
  EXPECT_EQ(item_of(tree, "rlimit_memlock").status, ItemStatus::ok);
  tree.write("proc/self/status", "CapEff:\t0000000000000000");
  tree.write("proc/self/limits", limits_table("unlimited", "90"));
  EXPECT_EQ(item_of(tree, "rlimit_memlock").status, ItemStatus::ok);
}

TEST(ReadinessLimits, RtThrottlingIsAWarningAndGarbageAFailure) {
  const FixtureTree tree("well_tuned");
  const std::string file = "proc/sys/kernel/sched_rt_runtime_us";
  const std::pair<const char*, ItemStatus> cases[] = {{"-1", ItemStatus::ok},
                                                      {"950000", ItemStatus::warn},
                                                      {"0", ItemStatus::warn},
                                                      {"-2", ItemStatus::fail},
                                                      {"1e6", ItemStatus::fail}};
  for (const auto& [value, status] : cases) {
    tree.write(file, value);
    EXPECT_EQ(item_of(tree, "sched_rt_runtime_us").status, status) << value;
  }
}

TEST(ReadinessParse, CpuListsAndMasks) {
  using fsae::rt::readiness::CpuSet;
  using fsae::rt::readiness::parse_cpu_list;
  using fsae::rt::readiness::parse_cpu_mask;
  EXPECT_EQ(parse_cpu_list("0-2,5\n"), (CpuSet{0, 1, 2, 5}));
  EXPECT_EQ(parse_cpu_list(""), CpuSet{});
  EXPECT_EQ(parse_cpu_list("(null)"), CpuSet{});
  EXPECT_EQ(parse_cpu_list("8191"), CpuSet{8191});
  EXPECT_FALSE(parse_cpu_list("8192"));
  EXPECT_FALSE(parse_cpu_list("3-1"));
  EXPECT_FALSE(parse_cpu_list("1,,2"));
  EXPECT_FALSE(parse_cpu_list("a"));
  EXPECT_EQ(parse_cpu_mask("f"), (CpuSet{0, 1, 2, 3}));
  EXPECT_EQ(parse_cpu_mask("00000001,00000008"), (CpuSet{3, 32}));
  EXPECT_FALSE(parse_cpu_mask("zz"));
  EXPECT_FALSE(parse_cpu_mask(""));
  EXPECT_EQ(fsae::rt::readiness::format_cpu_list({0, 1, 2, 5, 7, 8}), "0-2,5,7-8");
  EXPECT_EQ(fsae::rt::readiness::cmdline_value("a nohz_full=1 nohz_full=3 x", "nohz_full"), "3");
  EXPECT_FALSE(fsae::rt::readiness::cmdline_value("nohz_fullx=3", "nohz_full"));
}

TEST(ReadinessParse, TheTtyNameOfADevicePath) {
  EXPECT_EQ(fsae::rt::tty_name_of("/dev/ttyUSB7-not-here"), "ttyUSB7-not-here");
  EXPECT_EQ(fsae::rt::tty_name_of("/dev/pts/9999"), "pts/9999");
  EXPECT_EQ(fsae::rt::tty_name_of("/dev/null"), "null");
}

TEST(ReadinessJson, HasExactlyTheVerdictAndTheItemsFields) {
  const FixtureTree tree("broken_swap_on");
  fsae::rt::ReadinessInputs in;
  in.root = tree.root();
  in.loop_cpu = 3;
  const nlohmann::json j =
      nlohmann::json::parse(fsae::rt::format_report_json(fsae::rt::check_readiness(in)));
  ASSERT_EQ(j.size(), 2U);
  EXPECT_EQ(j.at("verdict"), "not_ready");
  for (const auto& i : j.at("items")) {
    ASSERT_EQ(i.size(), 4U) << i.dump();
    EXPECT_TRUE(i.at("name").is_string() && i.at("ok").is_boolean() && i.at("detail").is_string() &&
                i.at("fix").is_string())
        << i.dump();
    EXPECT_EQ(i.at("ok").get<bool>(), i.at("name") != "swap") << i.dump();
  }
}

}  // namespace
