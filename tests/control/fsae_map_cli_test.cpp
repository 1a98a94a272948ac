// fsae-map as a process: exit codes, messages and the files it writes.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "control/map/map_file.hpp"
#include "tests/control/map_test_util.hpp"
#include "tests/support/shell_run.hpp"

namespace fsae::control::map {
namespace {

using ToolRun = fsae::test::ShellRun;

ToolRun run(const std::string& args) {
  return fsae::test::shell_run_blocking(std::string(FSAE_MAP_BIN) + " " + args + " 2>&1");
}

TEST(ControlMapCli, ChecksTheExampleMaps) {
  const ToolRun r = run("check config/maps/example-loop.wyp config/maps/example-legacy.wyp");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("37 waypoints (closed lap"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("12 waypoints (open"), std::string::npos) << r.output;
}

TEST(ControlMapCli, ConvertsALegacyMapToGeoJsonAndBack) {
  test::TempDir dir;
  const auto json = (dir.path / "old.geojson").string();
  const auto wyp = (dir.path / "old.wyp").string();
  ASSERT_EQ(run("convert config/maps/example-legacy.wyp " + json).exit_code, 0);
  const ToolRun back = run("convert " + json + " " + wyp + " --version 1");
  ASSERT_EQ(back.exit_code, 0) << back.output;
  auto a = std::make_unique<Map>();
  auto b = std::make_unique<Map>();
  ASSERT_TRUE(load_map_file_blocking("config/maps/example-legacy.wyp", *a).ok());
  ASSERT_TRUE(load_map_file_blocking(wyp, *b).ok());
  ASSERT_EQ(a->waypoint_count, b->waypoint_count);
  for (std::size_t i = 0; i < a->waypoint_count; ++i) {
    EXPECT_NEAR(a->waypoints[i].pos.east_m, b->waypoints[i].pos.east_m, 1e-6);
    EXPECT_NEAR(a->waypoints[i].pos.north_m, b->waypoints[i].pos.north_m, 1e-6);
  }
}

// The example loop with `edge_m` of road each side of every waypoint, saved as `path`.
void write_edged_loop(const std::filesystem::path& path, double edge_m) {
  auto m = std::make_unique<Map>();
  ASSERT_TRUE(load_map_file_blocking("config/maps/example-loop.wyp", *m).ok());
  for (std::size_t i = 0; i < m->waypoint_count; ++i) {
    ASSERT_TRUE(set_waypoint_edges(*m, i, edge_m, edge_m).ok());
  }
  ASSERT_TRUE(save_map_file_blocking(path, *m).ok());
}

TEST(ControlMapCli, RacingLineIsStoredInsideTheEdges) {
  test::TempDir dir;
  const auto in = dir.path / "edged.wyp";
  const auto out = dir.path / "line.geojson";
  write_edged_loop(in, 3.0);
  const ToolRun r = run("racing-line " + in.string() + " " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("racing line of "), std::string::npos) << r.output;
  auto m = std::make_unique<Map>();
  ASSERT_TRUE(load_map_file_blocking(out, *m).ok());
  EXPECT_GT(m->racing_line_count, 10U);
  EXPECT_EQ(m->waypoint_count, 37U);
  EXPECT_DOUBLE_EQ(m->waypoints[3].left_edge_m, 3.0);
}

TEST(ControlMapCli, RacingLineRefusesNoEdgesAndANarrowRoad) {
  test::TempDir dir;
  const auto out = dir.path / "line.wyp";
  ToolRun r = run("racing-line config/maps/example-loop.wyp " + out.string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("no waypoint has road edges"), std::string::npos) << r.output;
  const auto narrow = dir.path / "narrow.wyp";
  // 0.9 m each side: under the 2 m the 1.4 m car and its 0.3 m margins need.
  write_edged_loop(narrow, 0.9);
  r = run("racing-line " + narrow.string() + " " + out.string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("point 0 "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("narrower than the car"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(ControlMapCli, BadFilesAndRequestsFailWithTheReason) {
  test::TempDir dir;
  const auto bad = dir.path / "bad.wyp";
  test::write_text(bad, "D,1,2\n0,x,1\n");
  ToolRun r = run("check " + bad.string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find(bad.string() + ":2: waypoint coordinate is not a finite number"),
            std::string::npos)
      << r.output;
  // A lap cannot be written in the original's format: refused, nothing written.
  r = run("convert config/maps/example-loop.wyp " + (dir.path / "lap.wyp").string() +
          " --version 1");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("version 1 cannot store a closed map"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir.path / "lap.wyp"));
  r = run("--set control.speed.max_speed_mps=99 check config/maps/example-loop.wyp");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("control.speed.max_speed_mps"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace fsae::control::map
