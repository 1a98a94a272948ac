// The map store on a temporary directory: save, reload, versions kept in order, and a map the
// format refuses leaves the store as it was.
#include "operator/map_store.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <memory>
#include <sstream>

#include "control/map/map_build.hpp"
#include "control/map/map_file.hpp"

namespace fsae::op {
namespace {

namespace fs = std::filesystem;

class Store : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("fsae-map-store-test-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  static std::unique_ptr<msg::Map> map_with(std::size_t waypoints) {
    auto m = std::make_unique<msg::Map>();
    m->has_datum = true;
    m->datum = {-31.98, 115.81, 0};
    for (std::size_t i = 0; i < waypoints; ++i) {
      EXPECT_TRUE(control::map::append_waypoint(*m, {0.0, 5.0 * static_cast<double>(i)}, 0).ok());
    }
    return m;
  }
  fs::path dir_;
};

TEST_F(Store, SavesReloadsAndKeepsEveryPreviousVersion) {
  MapStore store(dir_);
  std::size_t versions = 0;
  ASSERT_TRUE(store.save_blocking("a", *map_with(3), versions).ok());
  EXPECT_EQ(versions, 1U);
  ASSERT_TRUE(store.save_blocking("a", *map_with(4), versions).ok());
  ASSERT_TRUE(store.save_blocking("a", *map_with(5), versions).ok());
  EXPECT_EQ(versions, 3U);
  auto back = std::make_unique<msg::Map>();
  ASSERT_TRUE(store.load_blocking("a", *back).ok());
  EXPECT_EQ(back->waypoint_count, 5U);
  ASSERT_TRUE(control::map::load_map_file_blocking(dir_ / "a.versions" / "1.wyp", *back).ok());
  EXPECT_EQ(back->waypoint_count, 3U) << "1 is the first saved";
  ASSERT_TRUE(control::map::load_map_file_blocking(dir_ / "a.versions" / "2.wyp", *back).ok());
  EXPECT_EQ(back->waypoint_count, 4U);
  const auto list = store.list_blocking();
  ASSERT_EQ(list.size(), 1U);
  EXPECT_EQ(list[0].versions, 3U);
  EXPECT_EQ(list[0].waypoints, 5U);
}

TEST_F(Store, AMapTheFormatRefusesChangesNothing) {
  MapStore store(dir_);
  std::size_t versions = 0;
  ASSERT_TRUE(store.save_blocking("a", *map_with(3), versions).ok());
  std::stringstream before;
  before << std::ifstream(dir_ / "a.wyp").rdbuf();
  auto no_datum = map_with(3);
  no_datum->has_datum = false;
  EXPECT_FALSE(store.save_blocking("a", *no_datum, versions).ok());
  std::stringstream after;
  after << std::ifstream(dir_ / "a.wyp").rdbuf();
  EXPECT_EQ(before.str(), after.str());
  EXPECT_FALSE(fs::exists(dir_ / "a.versions"));
}

}  // namespace
}  // namespace fsae::op
