// Foxglove's JSON messages as fsae-mcap writes them: the field names and units the panels read
// (LocationFix covariance, PoseInFrame's quaternion from a yaw, PointCloud's packed points in
// the lidar frame), every schema a JSON Schema titled with its well-known name, and the
// events' words.
#include "car/mcap/foxglove_json.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>

#include "car/mcap/run_text.hpp"

namespace fsae::mcap {
namespace {

using nlohmann::json;

TEST(FoxgloveJson, EverySchemaIsAJsonSchemaTitledWithItsName) {
  for (std::size_t s = 0; s < kSchemaCount; ++s) {
    const json j = json::parse(schema_text(static_cast<Schema>(s)));
    EXPECT_EQ(j["title"], schema_name(static_cast<Schema>(s)));
    EXPECT_EQ(j["type"], "object");
    EXPECT_TRUE(j["properties"].is_object());
  }
  EXPECT_STREQ(schema_name(Schema::location_fix), "foxglove.LocationFix");
  EXPECT_STREQ(schema_name(Schema::point_cloud), "foxglove.PointCloud");
}

TEST(FoxgloveJson, LocationFixAndPoseCarryTheirFieldsAndUnits) {
  const json fix =
      json::parse(location_fix_json(3'500'000'001, "gps", Fix{52.5, 13.25, 40.0, true, 0.5}));
  EXPECT_EQ(fix["timestamp"]["sec"], 3);
  EXPECT_EQ(fix["timestamp"]["nsec"], 500'000'001);
  EXPECT_EQ(fix["latitude"], 52.5);
  EXPECT_EQ(fix["longitude"], 13.25);
  EXPECT_EQ(fix["altitude"], 40.0);
  EXPECT_EQ(fix["position_covariance"].size(), 9U);
  EXPECT_EQ(fix["position_covariance"][0], 0.25) << "sigma squared, m^2";
  EXPECT_EQ(fix["position_covariance"][1], 0.0);
  EXPECT_EQ(fix["position_covariance_type"], 2) << "DIAGONAL_KNOWN";
  const json none = json::parse(location_fix_json(0, "car", Fix{1, 2, 3, false, 0}));
  EXPECT_EQ(none["position_covariance_type"], 0) << "UNKNOWN";

  const double yaw = 0.7;
  const json pose = json::parse(pose_json(5, "run_enu", 10.0, -4.0, yaw));
  EXPECT_EQ(pose["frame_id"], "run_enu");
  EXPECT_EQ(pose["pose"]["position"]["x"], 10.0);
  EXPECT_EQ(pose["pose"]["position"]["y"], -4.0);
  const double z = pose["pose"]["orientation"]["z"], w = pose["pose"]["orientation"]["w"];
  EXPECT_NEAR(2 * std::atan2(z, w), yaw, 1e-12) << "a rotation about up by the yaw";
  EXPECT_NEAR(z * z + w * w, 1.0, 1e-12);

  const json tf = json::parse(frame_transform_json(5, "run_enu", "car", 1.0, 2.0, 0.5, yaw));
  EXPECT_EQ(tf["parent_frame_id"], "run_enu");
  EXPECT_EQ(tf["child_frame_id"], "car");
  EXPECT_EQ(tf["translation"]["z"], 0.5);
  EXPECT_EQ(tf["rotation"], pose["pose"]["orientation"]);
}

TEST(FoxgloveJson, PointCloudPacksEachPointInTheLidarFrameAndSkipsUnknownLayers) {
  auto scan = std::make_unique<drivers::ibeo::IbeoScan>();
  scan->rx_time_ns = 42;
  scan->point_count = 3;
  scan->points[0] = {0.0F, 10.0F, 0.3F, 0, 0, 0, 0};  // ahead, layer 0
  scan->points[1] = {static_cast<float>(std::numbers::pi / 2), 5.0F, 0.1F, 0, 2, 1, 0};  // left
  scan->points[2] = {0.0F, 7.0F, 0.1F, 0, 9, 0, 0};  // a layer the Lux has no angle for
  drivers::ibeo::LayerTable layers{};
  for (std::size_t k = 0; k < layers.kLayers; ++k) {
    layers.elevation_rad[k] = 0;
    layers.cos_elevation[k] = 1;
    layers.sin_elevation[k] = 0;
  }
  std::uint64_t skipped = 0;
  const json pc = json::parse(point_cloud_json(*scan, layers, skipped));
  EXPECT_EQ(skipped, 1U);
  EXPECT_EQ(pc["frame_id"], "lidar");
  EXPECT_EQ(pc["point_stride"], 18);
  ASSERT_EQ(pc["fields"].size(), 6U);
  EXPECT_EQ(pc["fields"][0]["name"], "x");
  EXPECT_EQ(pc["fields"][0]["type"], 7) << "FLOAT32";
  EXPECT_EQ(pc["fields"][4]["name"], "layer");
  EXPECT_EQ(pc["fields"][4]["type"], 1) << "UINT8";
  const std::string data = pc["data"];
  EXPECT_EQ(data.size(), (2U * 18 + 2) / 3 * 4) << "two points, base64";
  // The first point's x (10 m ahead) is the first float: "AAAgQQ" is 10.0f little-endian.
  EXPECT_EQ(data.substr(0, 6), "AAAgQQ");
}

TEST(RunText, EventsAreDescribedInWords) {
  msg::RunEvent e{};
  e.kind = static_cast<std::uint32_t>(msg::RunEventKind::ring_drop);
  e.stream = static_cast<std::uint32_t>(msg::RunStream::scans);
  e.index = 17;
  EXPECT_EQ(describe_event(e), "the scans ring refused message 17: the loop never saw it");
  EXPECT_TRUE(event_is_warning(e));
  e.kind = static_cast<std::uint32_t>(msg::RunEventKind::command);
  e.command.kind = static_cast<std::uint8_t>(msg::OperatorCommandKind::set_mode);
  e.command.mode = static_cast<std::uint8_t>(msg::CarMode::autonomous);
  e.command.laps = 2;
  e.command.seq = 5;
  EXPECT_EQ(describe_event(e), "set_mode autonomous (laps 2, seq 5)");
  EXPECT_FALSE(event_is_warning(e));
  e.kind = static_cast<std::uint32_t>(msg::RunEventKind::map_offer);
  e.generation = 3;
  e.detail = 2;
  EXPECT_EQ(describe_event(e), "map offer generation 3 taken (offer_seen 2)");
  e.kind = 99;
  EXPECT_EQ(describe_event(e), "run event of unknown kind 99");
}

}  // namespace
}  // namespace fsae::mcap
