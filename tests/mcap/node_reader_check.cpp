// The independent reader as a CTest: a real run directory (tests/real_run/real_run.hpp, the fixture
// made once per CTest run) through fsae-mcap, then tests/mcap/check_mcap.mjs (npm @mcap/core's
// stream and indexed readers) must agree with what fsae-mcap said it wrote. Exit 77 (CTest's
// SKIP_RETURN_CODE) when node or tests/mcap/node_modules is missing (`npm ci --prefix tests/mcap`,
// done by scripts/setup).
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/real_run/real_run.hpp"

namespace fs = std::filesystem;
using fsae::test::read_all;
using fsae::test::run_command;

int main() {
  const fs::path work =
      fs::temp_directory_path() / ("fsae-mcap-node-" + std::to_string(::getpid()));
  if (run_command({"node", "--version"}, "/dev/null") != 0) {
    std::puts("SKIP: node is not installed");
    return 77;
  }
  if (!fs::exists("tests/mcap/node_modules/@mcap/core/package.json")) {
    std::puts("SKIP: tests/mcap/node_modules is missing (npm ci --prefix tests/mcap)");
    return 77;
  }
  fs::remove_all(work);
  fs::create_directories(work);
  const fsae::test::RealRun run = fsae::test::shared_real_run(work / "own-run");
  if (!run.error.empty()) {
    std::printf("FAIL: no run directory: %s\n", run.error.c_str());
    return 1;
  }
  const fs::path out = work / "out.mcap";
  if (run_command({FSAE_MCAP_BINARY, run.run_dir.string(), out.string(), "--json"},
                  work / "mcap.json") != 0) {
    std::printf("FAIL: fsae-mcap: %s\n", read_all(work / "mcap.json").c_str());
    return 1;
  }
  const nlohmann::json got = nlohmann::json::parse(read_all(work / "mcap.json"));
  // What each topic must be, written here from the schemas' names (not from the exporter).
  const std::map<std::string, std::pair<std::string, std::vector<std::string>>> schemas = {
      {"/gps/fix", {"foxglove.LocationFix", {"latitude", "longitude", "position_covariance"}}},
      {"/estimate/fix", {"foxglove.LocationFix", {"latitude", "longitude"}}},
      {"/estimate/pose", {"foxglove.PoseInFrame", {"pose", "frame_id"}}},
      {"/cycle", {"fsae.Cycle", {"cycle", "wake_latency_us"}}},
      {"/map", {"foxglove.GeoJSON", {"geojson"}}},
      {"/lidar/points", {"foxglove.PointCloud", {"point_stride", "fields", "data"}}},
      {"/events", {"foxglove.Log", {"level", "message"}}},
      {"/tf", {"foxglove.FrameTransform", {"parent_frame_id", "child_frame_id", "rotation"}}},
      {"/raw/gps", {"", {}}},
      {"/raw/imu", {"", {}}},
      {"/raw/lidar", {"", {}}},
      {"/raw/lowlevel", {"", {}}}};
  nlohmann::json expected = {{"chunks", got["chunks"]}, {"messages", got["messages"]}};
  for (const auto& [topic, s] : schemas) {
    expected["topics"][topic] = {
        {"count", got["topics"][topic]},
        {"schema", s.first},
        {"message_encoding", s.first.empty() ? "application/octet-stream" : "json"},
        {"fields", s.second}};
  }
  std::ofstream(work / "expected.json") << expected.dump(2);
  const int code = std::system(("node tests/mcap/check_mcap.mjs '" + out.string() + "' '" +
                                (work / "expected.json").string() + "'")
                                   .c_str());
  fs::remove_all(work);
  return code == 0 ? 0 : 1;
}
