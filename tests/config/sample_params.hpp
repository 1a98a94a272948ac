// Two sample modules' parameters, shaped like real ones, shared by the config tests. Tests that
// check limits write them again as literals instead of reading them from here.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "config/params.hpp"

namespace cfgtest {

namespace cfg = fsae::config;

// No initializers: the declaration below is the only place defaults live.
struct LoopConfig {
  double rate_hz;
  int priority;
  int64_t overrun_budget_ns;
  bool lock_memory;
  std::string log_level;
};

struct GpsConfig {
  std::string port;
  int64_t baud;
  double timeout_s;
};

inline const cfg::Section<LoopConfig>& loop_section() {
  static const cfg::Section<LoopConfig> section{
      "loop",
      {cfg::real("rate_hz", &LoopConfig::rate_hz, "Hz", 1, 10000, 1000, "Control loop rate"),
       cfg::integer("priority", &LoopConfig::priority, "", 1, 99, 80,
                    "SCHED_FIFO priority of the loop thread"),
       cfg::integer("overrun_budget_ns", &LoopConfig::overrun_budget_ns, "ns", 0, 5'000'000,
                    200'000, "Lateness tolerated before a cycle counts as an overrun"),
       cfg::flag("lock_memory", &LoopConfig::lock_memory, true, "mlockall() before the loop"),
       cfg::text("log_level", &LoopConfig::log_level, "info",
                 {"trace", "debug", "info", "warn", "error"}, "Lowest log level written")}};
  return section;
}

inline const cfg::Section<GpsConfig>& gps_section() {
  static const cfg::Section<GpsConfig> section{
      "drivers.gps",
      {cfg::text("port", &GpsConfig::port, "/dev/ttyACM0", {}, "Serial device of the receiver"),
       cfg::integer("baud", &GpsConfig::baud, "baud", 4800, 921600, 115200, "Serial line rate"),
       cfg::real("timeout_s", &GpsConfig::timeout_s, "s", 0.05, 5.0, 0.5,
                 "Silence after which the receiver counts as lost")}};
  return section;
}

// A loader with both sample sections bound, as an executable would set it up.
struct Bound {
  LoopConfig loop{};
  GpsConfig gps{};
  cfg::Loader loader;
  Bound() {
    loader.bind(loop_section(), loop);
    loader.bind(gps_section(), gps);
  }
};

// The error a load is expected to raise; fails the test if it loads cleanly.
template <class F>
cfg::ConfigError expect_config_error(F&& load) {
  try {
    load();
  } catch (const cfg::ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "expected a ConfigError";
  return cfg::ConfigError("(no error)", "", -1, "");
}

// A scratch directory per test process and test, removed afterwards; ctest runs tests in parallel.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            ("fsae_config_" + std::to_string(::getpid()) + "_" + info->name());
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  std::filesystem::path write(const std::string& name, const std::string& text) const {
    const auto file = path_ / name;
    std::ofstream(file, std::ios::binary) << text;
    return file;
  }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace cfgtest
