// Runs the fsae-control binary as a user would and checks what it writes and prints.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "tests/rt/build_flavour.hpp"
#include "tests/support/shell_run.hpp"

namespace {

using ProcessRun = fsae::test::ShellRun;

// stdout and stderr together.
ProcessRun run_control(const std::string& args) {
  return fsae::test::shell_run_blocking(std::string(FSAE_CONTROL_BIN) + " " + args + " 2>&1");
}

// A printed config without its comments (they say where each value came from).
std::string values_only(const std::string& text) {
  std::string out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line[0] != '#') out += line + "\n";
  }
  return out;
}

std::filesystem::path temp_path(const std::string& name) {
  return std::filesystem::temp_directory_path() /
         ("fsae_cli_" + std::to_string(getpid()) + "_" + name);
}

TEST(FsaeControlCli, LoopOnlyWritesTheReport) {
  const auto report = temp_path("report.json");
  const auto hist = temp_path("hist.txt");
  const ProcessRun r = run_control(
      "--loop-only --rate-hz 1000 --duration-s 0.3 --priority 0 --set loop.warmup_s=0.1 "
      "--report-json " +
      report.string() + " --histogram-file " + hist.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(report);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["rate_hz"], 1000.0);
  EXPECT_EQ(j["cycles"], 300);
  EXPECT_EQ(j["heap_calls_after_warmup"], 0);
  if (fsae::test::kPageFaultsMeaningful) {
    EXPECT_EQ(j["page_faults_after_warmup"], 0);
  }
  EXPECT_TRUE(std::filesystem::exists(hist));
  EXPECT_FALSE(std::filesystem::exists(report.string() + ".tmp"));
  std::filesystem::remove(report);
  std::filesystem::remove(hist);
}

TEST(FsaeControlCli, OutOfRangeRateIsRejectedWithKeyAndRange) {
  const ProcessRun r = run_control("--loop-only --rate-hz 20000 --duration-s 0.1");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("loop.rate_hz"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("10000"), std::string::npos) << r.output;
}

TEST(FsaeControlCli, BadConfigFileNamesFileLineAndKey) {
  const auto cfg = temp_path("bad.toml");
  std::ofstream(cfg) << "[loop]\nrate_hz = 100.0\nfifo_prio = 3\n";
  const ProcessRun r = run_control("--loop-only --config " + cfg.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(cfg.filename().string() + ":3"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("fifo_prio"), std::string::npos) << r.output;
  std::filesystem::remove(cfg);
}

TEST(FsaeControlCli, PrintConfigShowsUnitsAndIsLoadableAgain) {
  const ProcessRun r = run_control("--print-config --rate-hz 250");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("rate_hz = 250"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("Hz"), std::string::npos);
  const auto cfg = temp_path("printed.toml");
  std::ofstream(cfg) << r.output;
  const ProcessRun again = run_control("--print-config --config " + cfg.string());
  EXPECT_EQ(again.exit_code, 0) << again.output;
  // The values must survive the trip; the comments may say where each came from.
  EXPECT_EQ(values_only(again.output), values_only(r.output));
  std::filesystem::remove(cfg);
}

// The shipped example must load, and must still say the defaults: regenerate it with
// `build/bin/fsae-control --print-config > config/fsae-control.toml` when parameters change.
TEST(FsaeControlCli, ShippedConfigLoadsAndMatchesTheDefaults) {
  const ProcessRun shipped = run_control("--print-config --config config/fsae-control.toml");
  ASSERT_EQ(shipped.exit_code, 0) << shipped.output;
  const ProcessRun defaults = run_control("--print-config");
  EXPECT_EQ(values_only(shipped.output), values_only(defaults.output));
}

// No watchdog has created the segment: after its wait it refuses to run, naming it.
TEST(FsaeControlCli, MissingWatchdogSegmentIsNamedAndRefused) {
  const std::string name = "/fsae_cli_no_watchdog_" + std::to_string(getpid());
  const ProcessRun r = run_control(
      "--loop-only --duration-s 0.2 --priority 0 --set safety_link.attach_wait_s=0.2 "
      "--safety-shm " +
      name);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find(name), std::string::npos) << r.output;
}

// Without --loop-only it is the whole job: a device that is not there refuses the run by name
// before any thread starts.
TEST(FsaeControlCli, WithoutLoopOnlyTheJobRefusesAMissingDeviceByName) {
  const ProcessRun r =
      run_control("--set car.app.control_shm_name=/fsae_cli_job_" + std::to_string(getpid()) +
                  " --set drivers.links.gps_path=/dev/fsae-no-such-gps");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("gps: serial /dev/fsae-no-such-gps"), std::string::npos) << r.output;
}

}  // namespace
