// The IBEO emulator's output decoded by our IbeoParser, against the scenario's geometry, and its
// command handling driven by our command builders.
#include "sim/devices/ibeo_emulator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "drivers/ibeo/ibeo_commands.hpp"
#include "drivers/ibeo/ibeo_parser.hpp"
#include "sim/scenario/scenario.hpp"

namespace fsae::sim {
namespace {

namespace ib = drivers::ibeo;
constexpr std::int64_t kMs = 1'000'000;
constexpr std::int64_t kUtc = 1'780'000'000'000'000'000;

std::string road(const char* verge, const std::string& extra = "") {
  return std::string(R"(name = "t"
[datum]
lat_deg = -31.98
lon_deg = 115.81
[start]
[track]
width_m = 8
cross_fall_pct = 2.0
grass_roughness_m = 0.05
verge = ")") +
         verge + R"("
[[track.point]]
east_m = 0
north_m = -50
[[track.point]]
east_m = 0
north_m = 200
[lidar]
range_noise_m = 0
)" + extra;
}

struct Rig {
  explicit Rig(const std::string& text)
      : s(parse_scenario(text, "t.toml")), truth(10), lux(s.lidar, s.track, s.obstacles, 5, kUtc) {
    Truth t;
    t.yaw_rad = M_PI / 2;  // north, along the road
    truth.push(t);
  }
  void run_to(std::int64_t t_ns) {
    while (now_ns < t_ns) {
      now_ns += kMs;
      std::string out;
      lux.poll(now_ns, truth, out);
      parser.feed(std::span(reinterpret_cast<const std::uint8_t*>(out.data()), out.size()),
                  [&](const auto& m) {
                    using T = std::decay_t<decltype(m)>;
                    if constexpr (std::is_same_v<T, ib::IbeoScan>) scans.push_back(m);
                    if constexpr (std::is_same_v<T, ib::IbeoObjectList>) objects.push_back(m);
                    if constexpr (std::is_same_v<T, ib::IbeoCommandReply>) replies.push_back(m);
                    if constexpr (std::is_same_v<T, ib::IbeoErrorWarning>) warnings.push_back(m);
                    if constexpr (std::is_same_v<T, ib::ParseError>) ++errors;
                  });
    }
  }
  void send(const ib::IbeoCommandFrame& f) { lux.receive(f.view(), now_ns); }

  Scenario s;
  TruthHistory truth;
  IbeoEmulator lux;
  ib::IbeoParser parser;
  std::int64_t now_ns = 0;
  std::vector<ib::IbeoScan> scans;
  std::vector<ib::IbeoObjectList> objects;
  std::vector<ib::IbeoCommandReply> replies;
  std::vector<ib::IbeoErrorWarning> warnings;
  int errors = 0;
};

// Height above the datum of a decoded point, and its lateral position, from the lidar pose.
void point_xyz(const Scenario& s, const ib::IbeoScanPoint& p, double& y, double& z) {
  // The beam in the scanner frame, then tilted nose-down by the mount pitch about y.
  const double el = kLayerElevationDeg[p.layer] * M_PI / 180;
  const double pitch = s.lidar.mount_pitch_deg * M_PI / 180;
  y = p.range_m * std::cos(el) * std::sin(p.angle_rad);
  z = s.lidar.mount_z_m + p.range_m * (std::sin(el) * std::cos(pitch) -
                                       std::cos(el) * std::cos(p.angle_rad) * std::sin(pitch));
}

TEST(IbeoEmulator, TwelvePointFiveHertzScansDecode) {
  Rig rig(road("grass"));
  rig.run_to(1000 * kMs);
  EXPECT_EQ(rig.errors, 0);
  ASSERT_EQ(rig.scans.size(), 12u);  // 80 ms rotations, each sent when it ends
  const auto& scan = rig.scans.back();
  EXPECT_EQ(scan.ticks_per_rotation, 11520);
  EXPECT_NEAR(scan.start_angle_rad, 50 * M_PI / 180, 1e-3);
  EXPECT_EQ(static_cast<std::uint16_t>(rig.scans[11].scan_number - rig.scans[0].scan_number), 11);
  EXPECT_EQ(scan.end_time_unix_ns - scan.start_time_unix_ns, 80 * kMs);
  // 110 deg at 0.25 deg, 4 layers, nearly every beam on the ground within 30 m.
  EXPECT_GT(scan.point_count, 1700u);
  EXPECT_LE(scan.point_count, 4u * 441u);
}

// A caller that fell a second behind (a loaded machine) gets the last two rotations, not
// twelve cast at once, and the scan numbers say how many were lost.
TEST(IbeoEmulator, AStalledCallerGetsTheLatestRotationsAndTheLostOnesAreNumbered) {
  Rig rig(road("grass"));
  rig.run_to(100 * kMs);
  ASSERT_EQ(rig.scans.size(), 1u);  // the rotation 0..80 ms
  rig.now_ns = 1100 * kMs;          // one poll, a second later
  rig.run_to(1101 * kMs);
  ASSERT_EQ(rig.scans.size(), 3u);
  EXPECT_EQ(rig.errors, 0);
  // Rotations end every 80 ms: 160 .. 1040 ms were due; the two newest (960, 1040) are sent.
  EXPECT_EQ(static_cast<std::uint16_t>(rig.scans[1].scan_number - rig.scans[0].scan_number), 11);
  EXPECT_EQ(static_cast<std::uint16_t>(rig.scans[2].scan_number - rig.scans[1].scan_number), 1);
  EXPECT_EQ(rig.lux.counters().scans_skipped, 10u);
  EXPECT_EQ(rig.lux.counters().scans, 3u);
}

TEST(IbeoEmulator, StraightAheadRangesMatchTheMountGeometry) {
  Rig rig(road("grass"));
  rig.run_to(100 * kMs);
  ASSERT_FALSE(rig.scans.empty());
  int checked = 0;
  for (std::uint32_t i = 0; i < rig.scans[0].point_count; ++i) {
    const auto& p = rig.scans[0].points[i];
    if (std::abs(p.angle_rad) > 1e-4) continue;
    // On the crown (height 0 at the centre line): range = h / sin(pitch - elevation).
    const double down = (4.0 - kLayerElevationDeg[p.layer]) * M_PI / 180;
    EXPECT_NEAR(p.range_m, 1.225 / std::sin(down), 0.02) << int(p.layer);
    ++checked;
  }
  EXPECT_EQ(checked, 4);
}

TEST(IbeoEmulator, RangeNoiseMatchesItsSigma) {
  Rig rig(road("grass", ""));  // range_noise_m = 0 in the base text; set it here
  rig.s.lidar.range_noise_m = 0.05;
  rig.s.lidar.start_angle_deg = 1;  // a narrow fan keeps the scans quick
  rig.s.lidar.end_angle_deg = -1;
  IbeoEmulator lux(rig.s.lidar, rig.s.track, rig.s.obstacles, 7, kUtc);
  double s2 = 0;
  int n = 0;
  for (int k = 1; k <= 100; ++k) {
    std::string out;
    lux.poll(k * 80 * kMs, rig.truth, out);
    for (const auto& h : lux.last_scan()) {
      if (std::abs(h.angle_rad) > 1e-4) continue;
      const double down = (4.0 - kLayerElevationDeg[h.layer]) * M_PI / 180;
      s2 += std::pow(h.range_m - 1.225 / std::sin(down), 2);
      ++n;
    }
  }
  ASSERT_EQ(n, 400);  // sigma's sampling error: 0.05 / sqrt(800) = 0.0018
  EXPECT_NEAR(std::sqrt(s2 / n), 0.05, 0.006);
}

TEST(IbeoEmulator, CurbsAreStepsAndTheRoadIsCrowned) {
  Rig rig(road("curb"));
  rig.run_to(100 * kMs);
  ASSERT_FALSE(rig.scans.empty());
  int road_pts = 0, curb_pts = 0;
  for (std::uint32_t i = 0; i < rig.scans[0].point_count; ++i) {
    double y = 0, z = 0;
    point_xyz(rig.s, rig.scans[0].points[i], y, z);
    if (std::abs(y) < 3.5) {
      EXPECT_NEAR(z, -0.02 * std::abs(y), 0.02);  // 2 % crown
      ++road_pts;
    } else if (std::abs(y) > 4.3 && std::abs(y) < 8) {
      EXPECT_NEAR(z, -0.08 + 0.12, 0.02);  // the kerb top: 12 cm above the road edge
      ++curb_pts;
    }
  }
  EXPECT_GT(road_pts, 300);
  EXPECT_GT(curb_pts, 100);
}

TEST(IbeoEmulator, GrassIsScatteredRoadIsNot) {
  Rig rig(road("grass"));
  rig.run_to(100 * kMs);
  double road_s2 = 0, grass_s2 = 0;
  int nr = 0, ng = 0;
  for (std::uint32_t i = 0; i < rig.scans[0].point_count; ++i) {
    double y = 0, z = 0;
    point_xyz(rig.s, rig.scans[0].points[i], y, z);
    if (std::abs(y) < 3.5) road_s2 += std::pow(z + 0.02 * std::abs(y), 2), ++nr;
    if (std::abs(y) > 4.5 && std::abs(y) < 10) grass_s2 += std::pow(z + 0.08, 2), ++ng;
  }
  ASSERT_GT(nr, 100);
  ASSERT_GT(ng, 100);
  EXPECT_LT(std::sqrt(road_s2 / nr), 0.01);
  EXPECT_GT(std::sqrt(grass_s2 / ng), 0.015);
}

TEST(IbeoEmulator, BoxObstacleIsHitAndReportedAsAnObject) {
  Rig rig(road("grass", R"([[obstacle]]
east_m = 1.0
north_m = 13.4
length_m = 2.0
width_m = 1.0
height_m = 1.2
heading_deg = 0
class = 5
)"));
  rig.run_to(100 * kMs);
  ASSERT_FALSE(rig.scans.empty());
  int on_box = 0;
  for (std::uint32_t i = 0; i < rig.scans[0].point_count; ++i) {
    const auto& p = rig.scans[0].points[i];
    // Box face at north 12.4, the lidar at 1.4 m ahead of the centre of mass: x = 11.0.
    const double x = p.range_m * std::cos(p.angle_rad);
    if (std::abs(x - 11.0) < 0.05 && p.range_m < 11.2) ++on_box;
  }
  EXPECT_GT(on_box, 10);
  ASSERT_FALSE(rig.objects.empty());
  ASSERT_EQ(rig.objects[0].object_count, 1u);
  const auto& o = rig.objects[0].objects[0];
  EXPECT_EQ(o.classification, 5);
  EXPECT_NEAR(o.reference_x_m, 12.0, 0.02);  // centre 13.4 north, lidar at 1.4
  EXPECT_NEAR(o.reference_y_m, -1.0, 0.02);  // 1 m east = right
  EXPECT_NEAR(o.box_length_m, 2.0, 0.02);
  EXPECT_NEAR(o.closest_x_m, 11.0, 0.02);
}

TEST(IbeoEmulator, ScanFrequencyCommandAndParameterReadBack) {
  Rig rig(road("grass"));
  rig.send(ib::make_set_scan_frequency(ib::ScanFrequency::hz_25, kUtc));
  rig.send(ib::make_set_parameter(ib::parameter::kScanFrequency, 5000, kUtc));  // not a Lux rate
  rig.send(ib::make_get_parameter(ib::parameter::kScanFrequency, kUtc));
  rig.run_to(1000 * kMs);
  ASSERT_EQ(rig.replies.size(), 3u);
  EXPECT_FALSE(rig.replies[0].failed);
  EXPECT_TRUE(rig.replies[1].failed);
  ASSERT_TRUE(rig.replies[2].has_parameter);
  EXPECT_EQ(rig.replies[2].parameter_value, 6400u);
  EXPECT_EQ(rig.scans.size(), 25u);
  // At 25 Hz the Lux halves its angular resolution.
  EXPECT_LT(rig.scans.back().point_count, 4u * 222u);
}

TEST(IbeoEmulator, StopStartAndOutputFlags) {
  Rig rig(road("grass"));
  rig.send(ib::make_stop_measure(kUtc));
  rig.run_to(500 * kMs);
  EXPECT_TRUE(rig.scans.empty());
  rig.send(ib::make_start_measure(kUtc));
  rig.send(ib::make_set_parameter(ib::parameter::kDataOutputFlags, 0x04, kUtc));  // objects off
  rig.run_to(1000 * kMs);
  EXPECT_EQ(rig.scans.size(), 6u);
  EXPECT_TRUE(rig.objects.empty());
}

TEST(IbeoEmulator, ErrorsAndWarningsOnRequest) {
  Rig rig(road("grass"));
  rig.lux.inject_error_warning({0x0200, 0, 0x0010, 0});
  rig.run_to(10 * kMs);
  ASSERT_EQ(rig.warnings.size(), 1u);
  EXPECT_TRUE(rig.warnings[0].apd_over_temperature);
  EXPECT_EQ(rig.warnings[0].warning_register_1, 0x0010);
}

TEST(IbeoEmulator, GarbageBetweenCommandsIsSkipped) {
  Rig rig(road("grass"));
  const std::string junk = "hello";
  rig.lux.receive(std::span(reinterpret_cast<const std::uint8_t*>(junk.data()), junk.size()), 0);
  rig.send(ib::make_get_status(kUtc));
  rig.run_to(5 * kMs);
  ASSERT_EQ(rig.replies.size(), 1u);
  EXPECT_TRUE(rig.replies[0].has_status);
  EXPECT_NEAR(rig.replies[0].temperature_degc, 35.0, 0.5);
  EXPECT_EQ(rig.lux.counters().bad_frames, 1u);
}

}  // namespace
}  // namespace fsae::sim
