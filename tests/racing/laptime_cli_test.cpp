// fsae-laptime as a process: the bound of a committed scenario by name and by path, --json,
// and a clear message with a non-zero exit for each kind of bad track.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/support/shell_run.hpp"

namespace {

namespace fs = std::filesystem;
using fsae::test::shell_run_blocking;
using fsae::test::ShellRun;

ShellRun laptime(const std::string& args) {
  return shell_run_blocking(std::string(FSAE_LAPTIME_BIN) + " " + args + " 2>&1");
}

// A scenario file in a fresh directory, removed with it.
struct TempScenario {
  fs::path dir;
  fs::path file;
  explicit TempScenario(const std::string& track_body) {
    std::string pattern = (fs::temp_directory_path() / "fsae-laptime-XXXXXX").string();
    dir = mkdtemp(pattern.data());
    file = dir / "test.toml";
    std::ofstream(file) << "name = \"test\"\n[datum]\nlat_deg = -31.98\nlon_deg = 115.8\n"
                           "alt_m = 20.0\n[start]\neast_m = 0.0\nnorth_m = 0.0\nheading_deg = 0.0\n"
                        << track_body;
  }
  ~TempScenario() { fs::remove_all(dir); }
};

std::string points(int count, double spacing_m) {
  std::string s;
  for (int i = 0; i < count; ++i) {
    s += "[[track.point]]\neast_m = 0.0\nnorth_m = " + std::to_string(i * spacing_m) + "\n";
  }
  return s;
}

TEST(RacingLaptimeCli, JsonLineForANamedScenario) {
  const ShellRun r = laptime("paper-loop --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  // The paper loop: two 60 m straights and two 10 m turns, about 183 m of centre line; the
  // bound is well under today's 22.8 s lap and over the 120 m of straights at top speed.
  EXPECT_GT(j.at("bound_s").get<double>(), 120.0 / 22.5);
  EXPECT_LT(j.at("bound_s").get<double>(), 22.8);
  EXPECT_NEAR(j.at("centre_length_m").get<double>(), 182.65, 0.01);
  EXPECT_GT(j.at("line_length_m").get<double>(), 150.0);
  EXPECT_LE(j.at("peak_lat_g").get<double>(), 1.3 + 1e-9);  // mu = 1.3
  EXPECT_TRUE(j.at("profile_converged").get<bool>());
}

TEST(RacingLaptimeCli, TableByPathAndTheDeclaredParametersApply) {
  const ShellRun r = laptime("config/scenarios/paper-loop.toml --every 50");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("fsae-laptime: paper-loop, closed track"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("speed_mps"), std::string::npos) << r.output;
  // Less grip, a slower bound: [control.racing] and [vehicle.dynamics] are the tool's inputs.
  const auto full = nlohmann::json::parse(laptime("paper-loop --json").output);
  const auto half = nlohmann::json::parse(
      laptime("paper-loop --json --set control.racing.grip_fraction=0.5").output);
  const auto slick = nlohmann::json::parse(
      laptime("paper-loop --json --set vehicle.dynamics.friction_coefficient=0.65").output);
  EXPECT_GT(half.at("bound_s").get<double>(), 1.2 * full.at("bound_s").get<double>());
  EXPECT_NEAR(slick.at("bound_s").get<double>(), half.at("bound_s").get<double>(), 1e-6);
}

TEST(RacingLaptimeCli, BadTracksAreRefusedByName) {
  {
    const ShellRun r = laptime("no-such-track");
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.output.find("no scenario 'no-such-track'"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("known: autocross"), std::string::npos) << r.output;
  }
  {
    const TempScenario two("[track]\nwidth_m = 6.0\n" + points(2, 50));
    const ShellRun r = laptime(two.file.string());
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.output.find("2 centre-line point(s); a line needs at least 3"), std::string::npos)
        << r.output;
  }
  {
    // 1.8 m of road for a 1.4 m car with 0.3 m each side: refused, naming the first point.
    const TempScenario narrow("[track]\nwidth_m = 1.8\n" + points(3, 50));
    const ShellRun r = laptime(narrow.file.string());
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.output.find("point 0 (E 0, N 0): road 0.9 m left + 0.9 m right is narrower"),
              std::string::npos)
        << r.output;
    // Just wide enough: 2.0 m.
    const TempScenario fits("[track]\nwidth_m = 2.0\n" + points(3, 50));
    EXPECT_EQ(laptime(fits.file.string() + " --json").exit_code, 0);
  }
  {
    // A 2.5 m circle 2.2 m wide: even its widest line is inside the 3.58 m turning circle.
    std::string body = "[track]\nclosed = true\nwidth_m = 2.2\n";
    for (int i = 0; i < 60; ++i) {
      const double a = 2 * M_PI * i / 60;
      body += "[[track.point]]\neast_m = " + std::to_string(2.5 * std::cos(a)) +
              "\nnorth_m = " + std::to_string(2.5 * std::sin(a)) + "\n";
    }
    const TempScenario tight(body);
    const ShellRun r = laptime(tight.file.string());
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.output.find("track too tight for the car at station"), std::string::npos)
        << r.output;
    EXPECT_NE(r.output.find("below the car's turning circle of 3.58"), std::string::npos)
        << r.output;
  }
  {
    const ShellRun r = laptime("paper-loop --set control.racing.grip_fraction=0");
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.output.find("control.racing.grip_fraction"), std::string::npos) << r.output;
  }
}

}  // namespace
