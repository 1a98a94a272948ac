#include "control/map/map_file.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>

#include <csignal>

#include "tests/control/map_test_util.hpp"

namespace fsae::control::map {
namespace {

using test::line_map;
using test::read_text;
using test::TempDir;
using test::write_text;

std::size_t entries(const std::filesystem::path& dir) {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++n;
  return n;
}

TEST(ControlMapFile, SaveThenLoadWypAndGeoJson) {
  TempDir dir;
  auto m = line_map(20);
  m->closed = true;
  for (const char* name : {"track.wyp", "track.geojson"}) {
    const auto path = dir.path / name;
    ASSERT_TRUE(save_map_file_blocking(path, *m).ok());
    auto back = std::make_unique<Map>();
    const Status s = load_map_file_blocking(path, *back);
    ASSERT_TRUE(s.ok()) << s.error;
    ASSERT_EQ(back->waypoint_count, 20U) << name;
    EXPECT_EQ(back->fence_count, 2U);
    EXPECT_TRUE(back->closed);
    EXPECT_NEAR(back->waypoints[19].pos.east_m, 19 * 5.5, 1e-6) << name;
    EXPECT_DOUBLE_EQ(back->waypoints[3].speed_limit_mps, 4.0);
  }
  EXPECT_EQ(entries(dir.path), 2U) << "no temporary file is left behind";
}

// A real write failure: RLIMIT_FSIZE makes write() fail with EFBIG part-way through the file
// (root ignores permission bits, so a read-only directory would prove nothing here).
TEST(ControlMapFile, FailedSaveLeavesTheOldFileIntactAndNoTemporary) {
  TempDir dir;
  const auto path = dir.path / "track.wyp";
  auto small = line_map(3);
  ASSERT_TRUE(save_map_file_blocking(path, *small).ok());
  const std::string before = read_text(path);

  auto big = line_map(4000);
  struct rlimit old_limit {};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &old_limit), 0);
  auto* old_handler = std::signal(SIGXFSZ, SIG_IGN);
  struct rlimit tight = old_limit;
  tight.rlim_cur = 4096;  // far less than the ~200 kB of the big map
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &tight), 0);
  const Status s = save_map_file_blocking(path, *big);
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &old_limit), 0);
  std::signal(SIGXFSZ, old_handler);

  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error.find("cannot write temporary file"), std::string::npos) << s.error;
  EXPECT_EQ(read_text(path), before);
  EXPECT_EQ(entries(dir.path), 1U) << "the temporary file was removed";
  auto back = std::make_unique<Map>();
  ASSERT_TRUE(load_map_file_blocking(path, *back).ok());
  EXPECT_EQ(back->waypoint_count, 3U);
}

TEST(ControlMapFile, SaveOverExistingReplacesIt) {
  TempDir dir;
  const auto path = dir.path / "t.wyp";
  write_text(path, "old content that is not a map");
  ASSERT_TRUE(save_map_file_blocking(path, *line_map(5)).ok());
  auto back = std::make_unique<Map>();
  ASSERT_TRUE(load_map_file_blocking(path, *back).ok());
  EXPECT_EQ(back->waypoint_count, 5U);
}

TEST(ControlMapFile, ErrorsNameThePath) {
  TempDir dir;
  auto m = std::make_unique<Map>();
  Status s = load_map_file_blocking(dir.path / "missing.wyp", *m);
  EXPECT_NE(s.error.find("missing.wyp: cannot open"), std::string::npos) << s.error;

  s = save_map_file_blocking(dir.path / "no-such-dir" / "t.wyp", *line_map(2));
  EXPECT_NE(s.error.find("cannot create temporary file"), std::string::npos) << s.error;

  auto no_datum = std::make_unique<Map>();
  s = save_map_file_blocking(dir.path / "t.wyp", *no_datum);
  EXPECT_NE(s.error.find("no datum"), std::string::npos) << s.error;
  EXPECT_EQ(entries(dir.path), 0U);

  const auto bad = dir.path / "bad.wyp";
  write_text(bad, "D,1,2\n0,1,2\nF,x,2\n");
  s = load_map_file_blocking(bad, *m);
  EXPECT_EQ(s.error, bad.string() + ":3: fence post coordinate is not a finite number");
}

TEST(ControlMapFile, RefusesAFileLargerThanTheBound) {
  TempDir dir;
  const auto path = dir.path / "huge.wyp";
  {
    std::ofstream out(path, std::ios::binary);
    const std::string line(1023, '#');
    for (std::size_t i = 0; i < (kMaxMapFileBytes >> 10) + 1; ++i) out << line << '\n';
  }
  auto m = std::make_unique<Map>();
  const Status s = load_map_file_blocking(path, *m);
  EXPECT_NE(s.error.find("bytes (at most"), std::string::npos) << s.error;
}

}  // namespace
}  // namespace fsae::control::map
