// The Runs page's data (operator/API.md "Runs") from a real fsae-control's run directory (on
// fsae-sim's paper loop, standing): the lidar viewer's scans decoded from captures/lidar.cap
// (a good index, the last, one past it, bad parameters, a run without a lidar capture, a
// corrupt capture named by its offset) and the series' route terms, null while the car follows
// no route (driving_test.cpp checks them real on an autonomous run); on a kerbed street, the
// kerbs found where they are. Each case works on a copy of the live run, so the counts it
// compares do not grow under it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <thread>

#include "msg/cycle_record.hpp"
#include "operator/run_scans.hpp"
#include "tests/operator/operator_rig.hpp"

namespace fsae::op::test {
namespace {

using namespace std::chrono_literals;
using safety::test::wait_until;

class RunsApi : public ::testing::Test {
 protected:
  void SetUp() override { start("config/scenarios/paper-loop.toml"); }
  void start(const std::string& scenario) {
    ASSERT_NO_THROW(rig_.start_car(scenario));
    ASSERT_NO_THROW(rig_.start_operator());
    console_ = Console(rig_.port());
    ASSERT_EQ(console_.login(kPassword).status, 200);
    // The live run, once its capture holds a few scans (the writer flushes every poll).
    nlohmann::json runs;
    ASSERT_TRUE(wait_until(
        [&] {
          runs = console_.get("/api/runs").json();
          if (!runs.is_array() || runs.empty() || runs[0]["cycles"].get<int>() < 50) return false;
          const Http s =
              console_.get("/api/runs/" + runs[0]["id"].get<std::string>() + "/scans?index=4");
          return s.status == 200;
        },
        kSlow * 30s))
        << runs.dump();
    live_ = runs[0]["id"];
  }
  // A still copy of the live run under the operator's run root.
  std::string copy(const std::string& name) const {
    fs::copy(runs_dir() / live_, runs_dir() / name, fs::copy_options::recursive);
    return name;
  }
  fs::path runs_dir() const { return rig_.dir() / "runs"; }
  Http scan(const std::string& id, const std::string& query) const {
    return console_.get("/api/runs/" + id + "/scans" + query);
  }
  Rig rig_;
  Console console_{0};
  std::string live_;
};

TEST_F(RunsApi, AScanIsServedInTheMapFrameAndAnIndexPastTheEndNamesTheCount) {
  const std::string id = copy("still-copy");
  const Http first = scan(id, "?index=0");
  ASSERT_EQ(first.status, 200) << first.body;
  const nlohmann::json s = first.json();
  EXPECT_EQ(s["index"], 0);
  const std::size_t count = s["count"].get<std::size_t>();
  // The live run had scan 4 when it was copied: a 12.5 Hz lidar over 0.5 s of cycles at least.
  EXPECT_GE(count, 5U);
  EXPECT_GT(s["stamp_ns"].get<std::int64_t>(), 0);
  ASSERT_TRUE(s["pose"].is_object()) << "the car stands with a fresh estimate: " << s["pose"];
  ASSERT_TRUE(s["points"].is_array());
  ASSERT_GT(s["points"].size(), 10U) << "the sim's loop has walls and posts to return";
  EXPECT_EQ(s["points"].size(), s["total_points"].get<std::size_t>());
  // Every point within the sim lidar's range (the Lux's 200 m) of where the car stands.
  const double e0 = s["pose"]["east_m"], n0 = s["pose"]["north_m"];
  for (const auto& p : s["points"]) {
    ASSERT_EQ(p.size(), 2U);
    const double d = std::hypot(p[0].get<double>() - e0, p[1].get<double>() - n0);
    EXPECT_LT(d, 205.0) << p;
  }
  for (const char* k : {"left_edge_m", "right_edge_m"}) {
    EXPECT_TRUE(s[k].is_null() || s[k].get<double>() >= 0.0) << k << " " << s[k];
  }
  EXPECT_TRUE(s["posts"].is_array());

  const Http last = scan(id, "?index=" + std::to_string(count - 1));
  EXPECT_EQ(last.status, 200) << last.body;
  EXPECT_EQ(last.json()["count"], count) << "the same index answers both";
  EXPECT_GE(last.json()["stamp_ns"].get<std::int64_t>(), s["stamp_ns"].get<std::int64_t>());
  const Http past = scan(id, "?index=" + std::to_string(count));
  EXPECT_EQ(past.status, 404) << past.body;
  EXPECT_NE(past.body.find("the run has " + std::to_string(count) + " scans"), std::string::npos)
      << past.body;
  for (const char* bad : {"", "?index=-1", "?index=x", "?index=1.5"}) {
    const Http b = scan(id, bad);
    EXPECT_EQ(b.status, 400) << bad << ": " << b.body;
    EXPECT_NE(b.body.find("index"), std::string::npos) << b.body;
  }
  EXPECT_EQ(scan("no-such-run", "?index=0").status, 404);

  // In-process, the same code: the index is built once per run and reused while scrubbing,
  // and its answer is the server's.
  RunScans direct;
  const nlohmann::ordered_json again = direct.scan_blocking(runs_dir() / id, 0);
  (void)direct.scan_blocking(runs_dir() / id, count - 1);
  (void)direct.scan_blocking(runs_dir() / id, count / 2);
  EXPECT_EQ(direct.builds(), 1U);
  EXPECT_EQ(nlohmann::json::parse(again.dump()), s);
  // The live run grows under it: an early scan is settled and keeps the index; one past the
  // indexed end builds it again.
  (void)direct.scan_blocking(runs_dir() / live_, 0);
  std::this_thread::sleep_for(300ms);
  (void)direct.scan_blocking(runs_dir() / live_, 0);
  EXPECT_EQ(direct.builds(), 2U) << "scan 0 of a growing run reuses its index";
  EXPECT_THROW((void)direct.scan_blocking(runs_dir() / live_, 1'000'000), ScanRequestError);
  EXPECT_EQ(direct.builds(), 3U) << "past the indexed end: indexed again";
}

// On the kerbed street (config/scenarios/curb-road.toml: 8 m between 12 cm kerbs, the car
// standing on its centre line at the start), the car's detector finds both kerbs in a scan:
// 4 m each side, written again here from the scenario, within the estimate's and the
// detector's spread; the edge lines lie beside the car, parallel to it.
class RunsApiOnKerbs : public RunsApi {
 protected:
  void SetUp() override { start("config/scenarios/curb-road.toml"); }
};

TEST_F(RunsApiOnKerbs, TheScanShowsTheKerbsAsTheCarsDetectorFindsThem) {
  const std::string id = copy("kerbs");
  const nlohmann::json s = scan(id, "?index=4").json();
  ASSERT_TRUE(s["left_edge_m"].is_number()) << s.dump().substr(0, 400);
  ASSERT_TRUE(s["right_edge_m"].is_number()) << s.dump().substr(0, 400);
  EXPECT_NEAR(s["left_edge_m"].get<double>(), 4.0, 0.5);
  EXPECT_NEAR(s["right_edge_m"].get<double>(), 4.0, 0.5);
  const double e0 = s["pose"]["east_m"], n0 = s["pose"]["north_m"];
  const double h = s["pose"]["heading_rad"];
  for (const char* k : {"left_edge", "right_edge"}) {
    ASSERT_EQ(s[k].size(), 2U) << k;
    // Signed lateral offset of each end from the car (left positive): compass heading h has
    // left = (-cos h, sin h) in (east, north).
    const double side = std::string(k) == "left_edge" ? 1.0 : -1.0;
    for (const auto& p : s[k]) {
      const double lateral =
          (p[0].get<double>() - e0) * -std::cos(h) + (p[1].get<double>() - n0) * std::sin(h);
      EXPECT_NEAR(side * lateral, 4.0, 0.7) << k << " " << p;
    }
  }
}

TEST_F(RunsApi, ARunWithoutALidarCaptureOrWithACorruptOneIsRefusedSayingWhich) {
  const std::string none = copy("no-lidar");
  fs::remove(runs_dir() / none / "captures" / "lidar.cap");
  const Http missing = scan(none, "?index=0");
  EXPECT_EQ(missing.status, 404) << missing.body;
  EXPECT_NE(missing.body.find("no lidar capture"), std::string::npos) << missing.body;

  // The second record's length made impossible (capture format: u32 header_bytes at 8, then
  // records of i64 rx_time_ns, u32 length, bytes).
  const std::string bad = copy("corrupt-lidar");
  const fs::path cap = runs_dir() / bad / "captures" / "lidar.cap";
  std::uint64_t second = 0;
  {
    std::fstream f(cap, std::ios::in | std::ios::out | std::ios::binary);
    std::uint32_t header_bytes = 0, first_length = 0;
    f.seekg(8);
    f.read(reinterpret_cast<char*>(&header_bytes), 4);
    f.seekg(header_bytes + 8);
    f.read(reinterpret_cast<char*>(&first_length), 4);
    ASSERT_TRUE(f) << "the copy holds at least one record";
    second = std::uint64_t{header_bytes} + 12 + first_length;
    const std::uint32_t impossible = 0xFFFFFFF0u;
    f.seekp(static_cast<std::streamoff>(second + 8));
    f.write(reinterpret_cast<const char*>(&impossible), 4);
  }
  const Http corrupt = scan(bad, "?index=0");
  EXPECT_EQ(corrupt.status, 422) << corrupt.body;
  EXPECT_NE(corrupt.body.find("offset " + std::to_string(second)), std::string::npos)
      << corrupt.body;
}

TEST_F(RunsApi, TheSeriesRouteTermsAreNullWhileNoRouteIsFollowedAndAnOldLogIsRefused) {
  const std::string id = copy("standing");
  const nlohmann::json series = console_.get("/api/runs/" + id + "/series").json();
  ASSERT_TRUE(series["t_s"].is_array()) << series.dump().substr(0, 300);
  const std::size_t n = series["t_s"].size();
  ASSERT_GT(n, 50U);
  for (const char* k : {"cross_track_m", "heading_error_rad", "wake_latency_us"}) {
    ASSERT_EQ(series[k].size(), n) << k;
  }
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_TRUE(series["cross_track_m"][i].is_null()) << "stopped, no route: cycle " << i;
    EXPECT_TRUE(series["heading_error_rad"][i].is_null()) << "cycle " << i;
    EXPECT_GE(series["wake_latency_us"][i].get<double>(), 0.0) << "woken after its release";
  }

  // A cycles.bin of layout version 1 (before the route terms): named with both versions.
  {
    std::fstream f(runs_dir() / id / "cycles.bin", std::ios::in | std::ios::out | std::ios::binary);
    const std::uint32_t v1[2] = {1, 352};
    f.seekp(8);
    f.write(reinterpret_cast<const char*>(v1), sizeof v1);
  }
  const Http old = console_.get("/api/runs/" + id + "/series");
  EXPECT_EQ(old.status, 409) << old.body;
  EXPECT_NE(old.body.find("cycles.bin: record version 1 of 352 bytes"), std::string::npos)
      << old.body;
  EXPECT_NE(old.body.find("reads version " + std::to_string(msg::CycleRecord::kVersion)),
            std::string::npos)
      << old.body;
  EXPECT_EQ(scan(id, "?index=0").status, 409) << "the viewer needs the poses too";
}

}  // namespace
}  // namespace fsae::op::test
