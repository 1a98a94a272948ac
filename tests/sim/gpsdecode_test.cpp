// The GPS emulator's stream through gpsd's own decoder (Debian gpsd-clients' gpsdecode), an
// implementation independent of ours. Skipped, saying why, where gpsdecode is not installed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "sim/devices/gps_emulator.hpp"

namespace fsae::sim {
namespace {

std::string find_gpsdecode() {
  for (const char* dir : {"/usr/bin", "/usr/local/bin", "/bin"}) {
    const auto p = std::filesystem::path(dir) / "gpsdecode";
    if (std::filesystem::exists(p)) return p.string();
  }
  return {};
}

TEST(Gpsdecode, EmulatorStreamDecodesToTruthWithinTheConfiguredNoise) {
  const std::string tool = find_gpsdecode();
  if (tool.empty()) GTEST_SKIP() << "gpsdecode not installed (Debian package gpsd-clients)";
  const Datum datum(-31.980569, 115.817807, 20.0);
  GpsProfile profile = gps_profile_section().defaults();
  profile.bias_sigma_m = 0;  // white noise only, so each fix's error bound is simple
  profile.white_sigma_m = 0.5;
  GpsEmulator gps(profile, datum, 9, 1'780'000'000'000'000'000);
  TruthHistory truth(100);
  std::string nmea;
  for (int i = 0; i <= 3000; ++i) {  // 30 s at 100 Hz, driving north at 5 m/s from (10, 0)
    Truth t;
    t.time_ns = i * 10'000'000LL;
    t.east_m = 10;
    t.north_m = 0.05 * i;
    t.vn_mps = 5;
    truth.push(t);
    gps.poll(t.time_ns, truth, nmea);
  }
  const auto dir = std::filesystem::temp_directory_path();
  const auto in = dir / ("gpsdecode-in-" + std::to_string(::getpid()) + ".nmea");
  const auto out = dir / ("gpsdecode-out-" + std::to_string(::getpid()) + ".json");
  std::ofstream(in, std::ios::binary) << nmea;
  const std::string cmd = tool + " < " + in.string() + " > " + out.string();
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  std::ifstream result(out);
  int fixes = 0;
  for (std::string line; std::getline(result, line);) {
    const auto j = nlohmann::json::parse(line, nullptr, false);
    if (j.is_discarded() || j.value("class", "") != "TPV" || !j.contains("lat")) continue;
    double e = 0, n = 0, u = 0;
    datum.to_enu({j["lat"].get<double>(), j["lon"].get<double>(), 0}, e, n, u);
    EXPECT_NEAR(e, 10.0, 5 * 0.5 + 0.2);  // 5 sigma plus the 4-decimal minute quantum
    EXPECT_GT(n, -5 * 0.5 - 0.2);
    EXPECT_LT(n, 150 + 5 * 0.5 + 0.2);
    ++fixes;
  }
  std::filesystem::remove(in);
  std::filesystem::remove(out);
  EXPECT_GT(fixes, 100);  // 5 Hz for 30 s: gpsdecode reports a TPV per fix cycle
}

}  // namespace
}  // namespace fsae::sim
