// fsae-rtcheck and fsae-control's start-up check, run as processes: the JSON, the text and the
// exit codes on fixture trees and on this machine; fsae-control refusing with loop.require_rt.
#include <arpa/inet.h>
#include <fcntl.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "tests/rt/readiness/fixture_tree.hpp"
#include "tests/support/shell_run.hpp"

namespace {

using fsae::rt::test::FixtureTree;

using ProcessRun = fsae::test::ShellRun;

// stdout, plus stderr when asked.
ProcessRun run(const std::string& command, bool with_stderr) {
  return fsae::test::shell_run_blocking(command + (with_stderr ? " 2>&1" : " 2>/dev/null"));
}

ProcessRun rtcheck(const std::string& args, bool with_stderr = false) {
  return run(std::string(FSAE_RTCHECK_BIN) + " " + args, with_stderr);
}

// The car's config on well_tuned: the loop on CPU 3 (the serial paths are the defaults,
// /dev/ttyUSB0, /dev/ttyUSB1 and /dev/ttyACM0, whose tty names the tree knows).
const std::string kOnCpu3 = " --set loop.cpu=3";

// The names of the items with ok=false; checks the JSON's shape on the way.
std::set<std::string> failed_items(const nlohmann::json& j) {
  EXPECT_EQ(j.size(), 2U) << j.dump();
  std::set<std::string> failed;
  for (const auto& i : j.at("items")) {
    EXPECT_EQ(i.size(), 4U) << i.dump();
    EXPECT_TRUE(i.at("detail").is_string() && i.at("fix").is_string()) << i.dump();
    if (!i.at("ok").get<bool>()) failed.insert(i.at("name").get<std::string>());
  }
  EXPECT_EQ(j.at("verdict"), failed.empty() ? "ready" : "not_ready") << j.dump();
  return failed;
}

TEST(RtcheckProcess, AWellTunedTreeIsReadyAndExits0) {
  const FixtureTree tree("well_tuned");
  const ProcessRun r = rtcheck("--json --root " + tree.root().string() + kOnCpu3);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json j = nlohmann::json::parse(r.output);
  EXPECT_EQ(failed_items(j), std::set<std::string>{});
  EXPECT_EQ(j.at("items").size(), 16U) << r.output;  // 13 system items, 3 serial devices
}

TEST(RtcheckProcess, ThisVmTreeIsNotReadyAndExits1NamingEveryReason) {
  const FixtureTree tree("this_vm");
  const ProcessRun r = rtcheck("--json --root " + tree.root().string());
  ASSERT_EQ(r.exit_code, 1) << r.output;
  const std::set<std::string> expected = {"preempt_rt",
                                          "isolated_cpus",
                                          "nohz_full",
                                          "rcu_nocbs",
                                          "irq_affinity",
                                          "latency_timer:ttyUSB0",
                                          "latency_timer:ttyUSB1",
                                          "latency_timer:ttyACM0"};
  EXPECT_EQ(failed_items(nlohmann::json::parse(r.output)), expected) << r.output;
}

TEST(RtcheckProcess, ABrokenTreeFailsOnlyItsItem) {
  const FixtureTree tree("broken_latency_16");
  const ProcessRun r = rtcheck("--json --root " + tree.root().string() + kOnCpu3);
  ASSERT_EQ(r.exit_code, 1) << r.output;
  EXPECT_EQ(failed_items(nlohmann::json::parse(r.output)),
            std::set<std::string>{"latency_timer:ttyUSB1"});
}

TEST(RtcheckProcess, TheTextHasOneLinePerItemTheFixesAndTheVerdict) {
  const FixtureTree tree("broken_thp_always");
  const ProcessRun r = rtcheck("--root " + tree.root().string() + kOnCpu3);
  ASSERT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("FAIL transparent_hugepages: transparent huge pages: always"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("     fix: transparent_hugepage=madvise"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("ok   preempt_rt: kernel 6.1.0-28-rt-amd64"), std::string::npos);
  EXPECT_TRUE(r.output.ends_with("verdict: not ready (failed: transparent_hugepages)\n"))
      << r.output;
}

TEST(RtcheckProcess, BadUsageExits2NamingWhatWasWrong) {
  ProcessRun r = rtcheck("--no-such-option", true);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--no-such-option"), std::string::npos) << r.output;
  r = rtcheck("--set loop.cpu=abc", true);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("loop.cpu"), std::string::npos) << r.output;
  r = rtcheck("--root /no/such/root", true);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("'/no/such/root' is not a directory"), std::string::npos) << r.output;
}

TEST(RtcheckProcess, OnThisMachineItExits0Or1WithWellFormedJson) {
  const ProcessRun r = rtcheck("--json");
  ASSERT_TRUE(r.exit_code == 0 || r.exit_code == 1) << r.exit_code << " " << r.output;
  const nlohmann::json j = nlohmann::json::parse(r.output, nullptr, false);
  ASSERT_FALSE(j.is_discarded()) << r.output;
  EXPECT_EQ(failed_items(j).empty(), r.exit_code == 0) << r.output;
}

// Devices fsae-control can open: three pseudo-terminals for the serial ports (their tty names,
// pts/N, are ok in the check) and a listening socket for the lidar. Nothing answers, so the
// start-ups time out after car.app.startup_timeout_s, past the check.
class OpenableDevices {
 public:
  OpenableDevices() {
    for (int& fd : masters_) {
      fd = ::posix_openpt(O_RDWR | O_NOCTTY);
      if (fd < 0 || ::grantpt(fd) != 0 || ::unlockpt(fd) != 0) throw std::runtime_error("pty");
    }
    listener_ = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t len = sizeof addr;
    if (listener_ < 0 || ::bind(listener_, reinterpret_cast<sockaddr*>(&addr), len) != 0 ||
        ::listen(listener_, 4) != 0 ||
        ::getsockname(listener_, reinterpret_cast<sockaddr*>(&addr), &len) != 0) {
      throw std::runtime_error("lidar listener");
    }
    port_ = ntohs(addr.sin_port);
  }
  ~OpenableDevices() {
    for (const int fd : masters_) ::close(fd);
    ::close(listener_);
  }
  OpenableDevices(const OpenableDevices&) = delete;
  OpenableDevices& operator=(const OpenableDevices&) = delete;

  [[nodiscard]] std::string args() const {
    return " --set drivers.links.gps_path=" + std::string(::ptsname(masters_[0])) +
           " --set drivers.links.imu_path=" + std::string(::ptsname(masters_[1])) +
           " --set drivers.lowlevel.device=" + std::string(::ptsname(masters_[2])) +
           " --set drivers.ibeo.host=127.0.0.1 --set drivers.ibeo.port=" + std::to_string(port_);
  }

 private:
  std::array<int, 3> masters_{};
  int listener_ = -1;
  int port_ = 0;
};

// fsae-control with its check pointed at a tree; a control segment and a run directory of its
// own, so a start that gets past the check touches no other test's car.
ProcessRun control(const FixtureTree& tree, const std::string& extra) {
  const OpenableDevices devices;
  const std::string id = std::to_string(::getpid());
  return run(std::string(FSAE_CONTROL_BIN) + " --set rtcheck.root=" + tree.root().string() +
                 kOnCpu3 + " --priority 0 --set car.app.control_shm_name=/fsae_rtcheck_test_" + id +
                 " --set car.app.run_dir_root=" + (tree.root() / "runs").string() +
                 " --set car.app.startup_timeout_s=0.5" + devices.args() + " " + extra,
             true);
}

TEST(RtcheckProcess, FsaeControlWithRequireRtRefusesAFailedItemNamingIt) {
  const FixtureTree tree("broken_irqs_on_rt_cpu");
  const ProcessRun r = control(tree, "--set loop.require_rt=true");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("RT readiness: not ready (failed: irq_affinity)"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("loop.require_rt is set and this PC is not ready for real-time work: "
                          "failed irq_affinity"),
            std::string::npos)
      << r.output;
}

TEST(RtcheckProcess, FsaeControlWithoutRequireRtLogsTheVerdictAndGoesOn) {
  const FixtureTree broken("broken_swap_on"), ready("well_tuned");
  const ProcessRun warned = control(broken, "");
  EXPECT_NE(warned.output.find("RT readiness: not ready (failed: swap)"), std::string::npos)
      << warned.output;
  EXPECT_EQ(warned.output.find("loop.require_rt is set"), std::string::npos) << warned.output;
  // Past the check, on to the devices' start-ups, which nothing answers.
  const ProcessRun passed = control(ready, "--set loop.require_rt=true");
  EXPECT_NE(passed.output.find("RT readiness: ready"), std::string::npos) << passed.output;
  EXPECT_EQ(passed.output.find("loop.require_rt is set and this PC"), std::string::npos)
      << passed.output;
}

}  // namespace
