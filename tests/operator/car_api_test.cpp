// fsae-operator with a real fsae-control and fsae-sim (operator/API.md "Live" and "Driving"):
// commands accepted and refused with control's own reason, a map loaded into control and
// refused while driving, the live stream at operator.sse_rate_hz with a client that does not
// read dropped, and control independent of the operator (killed, restarted). No watchdog
// here: driving itself is driving_test.cpp, on tests/mission's whole car.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>

#include <algorithm>
#include <thread>

#include "tests/operator/operator_rig.hpp"

namespace fsae::op::test {
namespace {

using namespace std::chrono_literals;
using safety::test::wait_until;

class CarApi : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_NO_THROW(rig_.start_car());
    ASSERT_NO_THROW(rig_.start_operator());
    console_ = Console(rig_.port());
    ASSERT_EQ(console_.login(kPassword).status, 200);
    ASSERT_EQ(console_.send("PUT", "/api/maps/loop", example_map_json().dump()).status, 200);
  }
  std::string car_mode() const {
    const nlohmann::json s = rig_.car_state();
    return s.is_null() ? "" : s["car_mode"].get<std::string>();
  }
  Rig rig_;
  Console console_{0};
};

TEST_F(CarApi, CommandsAreAcceptedOrRefusedWithControlsReason) {
  const Http state = console_.get("/api/state");
  ASSERT_EQ(state.status, 200);
  EXPECT_EQ(state.json()["control_alive"], true) << state.body;
  EXPECT_EQ(state.json()["vehicle"]["device_health"]["gps"], "streaming");
  const Http no_map = console_.post("/api/control/mode", {{"mode", "autonomous"}});
  EXPECT_EQ(no_map.status, 409) << no_map.body;
  EXPECT_NE(no_map.body.find("no_map"), std::string::npos) << no_map.body;
  const Http bad_mode = console_.post("/api/control/mode", {{"mode", "warp"}});
  EXPECT_EQ(bad_mode.status, 400);
  EXPECT_NE(bad_mode.body.find("mode"), std::string::npos);
  const Http bad_laps = console_.post("/api/control/mode", {{"mode", "autonomous"}, {"laps", -1}});
  EXPECT_EQ(bad_laps.status, 400);
  EXPECT_NE(bad_laps.body.find("laps"), std::string::npos);
  const Http loaded = console_.post("/api/control/load_map", {{"name", "loop"}});
  ASSERT_EQ(loaded.status, 200) << loaded.body;
  EXPECT_EQ(rig_.car_state()["map_generation"], 1);
  EXPECT_EQ(console_.post("/api/control/load_map", {{"name", "nothing"}}).status, 404);
  const Http record = console_.post("/api/control/mode", {{"mode", "record"}});
  ASSERT_EQ(record.status, 200) << record.body;
  EXPECT_EQ(car_mode(), "record");
  // While driving: a map is refused by control with its reason, and so is manual drive.
  const Http while_driving = console_.post("/api/control/load_map", {{"name", "loop"}});
  EXPECT_EQ(while_driving.status, 409) << while_driving.body;
  EXPECT_NE(while_driving.body.find("not_in_this_mode"), std::string::npos) << while_driving.body;
  EXPECT_EQ(rig_.car_state()["map_generation"], 1) << "the loaded map is kept";
  const Http drive =
      console_.post("/api/control/drive", {{"steering", 0}, {"throttle", 0.2}, {"brake", 0}});
  EXPECT_EQ(drive.status, 409) << drive.body;
  const Http out_of_range =
      console_.post("/api/control/drive", {{"steering", 1.5}, {"throttle", 0}, {"brake", 0}});
  EXPECT_EQ(out_of_range.status, 400);
  EXPECT_NE(out_of_range.body.find("steering"), std::string::npos);
  const Http stop = console_.send("POST", "/api/control/stop", "");
  EXPECT_EQ(stop.status, 200) << stop.body;
  EXPECT_EQ(car_mode(), "stopped");
}

struct Events {
  std::vector<std::uint64_t> cycles;  // of the states, in arrival order
  std::size_t scans = 0, scan_points = 0;
};

// Reads /api/events for `seconds`.
Events read_events(const Console& c, double seconds) {
  Events ev;
  read_sse_blocking(c, seconds,
                    [&](const std::string& name, const nlohmann::json& j, std::int64_t) {
                      if (name == "scan") {
                        ++ev.scans;
                        ev.scan_points += j["points"].size();
                      } else if (name == "state" && j["vehicle"].is_object()) {
                        ev.cycles.push_back(j["vehicle"]["cycle"]);
                      }
                    });
  return ev;
}

TEST_F(CarApi, EventsDeliverStatesAtTheRateAndAClientThatDoesNotReadIsDropped) {
  // A client that never reads: a small receive window, so the operator's writes block soon.
  const int sock = ::socket(AF_INET, SOCK_STREAM, 0);
  const int small = 4096;
  ::setsockopt(sock, SOL_SOCKET, SO_RCVBUF, &small, sizeof small);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<std::uint16_t>(rig_.port()));
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ASSERT_EQ(::connect(sock, reinterpret_cast<sockaddr*>(&addr), sizeof addr), 0);
  const std::string get =
      "GET /api/events HTTP/1.1\r\nHost: 127.0.0.1\r\nCookie: " + console_.cookie() + "\r\n\r\n";
  ASSERT_EQ(::send(sock, get.data(), get.size(), 0), static_cast<ssize_t>(get.size()));

  constexpr double kSeconds = 4.0;
  const auto t0 = std::chrono::steady_clock::now();
  const Events events = read_events(console_, kSeconds);
  const std::vector<std::uint64_t>& cycles = events.cycles;
  const double elapsed_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double rate_hz = static_cast<double>(cycles.size()) / elapsed_s;
  std::printf("SSE: %zu states in %.2f s = %.1f Hz (operator.sse_rate_hz = 20)\n", cycles.size(),
              elapsed_s, rate_hz);
  // 20 Hz written again here; a loaded machine may delay a few wake-ups, not a fifth of them.
  EXPECT_GE(rate_hz, 0.8 * 20.0 / kSlow);
  for (std::size_t i = 1; i < cycles.size(); ++i) {
    EXPECT_GE(cycles[i], cycles[i - 1]) << "states arrive in order";
  }
  ASSERT_GE(cycles.size(), 2U);
  EXPECT_GT(cycles.back(), cycles.front()) << "each event is a fresh state";
  // The simulated Lux scans at 12.5 Hz; each scan control processed is sent once.
  std::printf("SSE: %zu scans, %zu points\n", events.scans, events.scan_points);
  EXPECT_GE(events.scans, 1U);
  EXPECT_GT(events.scan_points, 0U);
  EXPECT_LE(events.scan_points, events.scans * 1024) << "ScanSnapshot::kMaxPoints = 1024";

  bool dropped =
      wait_until([&] { return console_.get("/api/status").json()["sse_dropped"].get<int>() >= 1; },
                 kSlow * 60s);
  EXPECT_TRUE(dropped) << console_.get("/api/status").body;
  ::close(sock);
  // A reading client is served after the drop as before.
  EXPECT_GE(read_events(console_, 1.0).cycles.size(), 5U / kSlow);
}

// The car never depends on the operator: killed mid-command-stream, control keeps its mode
// and its loop; a restarted operator finds the segment again and its commands are answered.
// (Driving and braking with the watchdog permitting: driving_test.cpp.)
TEST_F(CarApi, AKilledOperatorLeavesControlInItsModeAndARestartedOneReattaches) {
  ASSERT_EQ(console_.post("/api/control/load_map", {{"name", "loop"}}).status, 200);
  const Http go = console_.post("/api/control/mode", {{"mode", "autonomous"}, {"laps", 3}});
  ASSERT_EQ(go.status, 200) << go.body;
  rig_.kill_operator();
  const std::uint64_t cycle0 = rig_.car_state()["cycle"];
  // The loop keeps cycling: a count, not a rate (a loaded machine skips periods; at 100 Hz 50
  // cycles take 0.5 s).
  EXPECT_TRUE(wait_until(
      [&] {
        const nlohmann::json s = rig_.car_state();
        return s.is_object() && s["cycle"].get<std::uint64_t>() > cycle0 + 50;
      },
      kSlow * 10s))
      << rig_.car_state().dump();
  const nlohmann::json after = rig_.car_state();
  EXPECT_EQ(after["car_mode"], "autonomous") << "control runs on without the operator";
  EXPECT_LT(after["age_s"].get<double>(), 0.5 * kSlow);
  ASSERT_NO_THROW(rig_.start_operator());
  console_ = Console(rig_.port());
  ASSERT_EQ(console_.login(kPassword).status, 200);
  const Http stop = console_.send("POST", "/api/control/stop", "");
  EXPECT_EQ(stop.status, 200) << stop.body;
  EXPECT_EQ(car_mode(), "stopped");
}

// The runs (operator/API.md "Runs") of the live fsae-control: listed, its series from
// cycles.bin, its directory as a tar; bad ids and parameters refused.
TEST_F(CarApi, TheRunningCarsRunIsListedWithItsSeriesAndDownload) {
  nlohmann::json runs;
  ASSERT_TRUE(wait_until(
      [&] {
        runs = console_.get("/api/runs").json();
        return runs.is_array() && !runs.empty() && runs[0]["cycles"].get<int>() > 20;
      },
      kSlow * 20s))
      << runs.dump();
  const std::string id = runs[0]["id"];
  EXPECT_EQ(runs[0]["killed"], true) << "no summary.json while it runs";
  const nlohmann::json series = console_.get("/api/runs/" + id + "/series?every=5").json();
  ASSERT_TRUE(series["t_s"].is_array()) << series.dump();
  const std::size_t n = series["t_s"].size();
  EXPECT_GT(n, 3U);
  for (const char* k : {"east_m", "north_m", "speed_mps", "steering", "brake", "compute_us"}) {
    EXPECT_EQ(series[k].size(), n) << k;
  }
  // every=5 at 100 Hz: 50 ms apart, or more where the loop overran and skipped a period (a
  // loaded machine: CI once saw 90 ms between the first two). Never less, and on time at least
  // once.
  double least_gap_s = 1e9;
  for (std::size_t i = 1; i < n; ++i) {
    const double gap_s = series["t_s"][i].get<double>() - series["t_s"][i - 1].get<double>();
    EXPECT_GE(gap_s, 0.05 - 0.001) << "records " << i - 1 << " and " << i;
    least_gap_s = std::min(least_gap_s, gap_s);
  }
  EXPECT_NEAR(least_gap_s, 0.05, 0.001);
  EXPECT_EQ(console_.get("/api/runs/" + id + "/series?every=0").status, 400);
  EXPECT_EQ(console_.get("/api/runs/no-such-run/series").status, 404);
  EXPECT_EQ(console_.get("/api/runs/../maps/series").status, 404);
  const Http tar = console_.get("/api/runs/" + id + "/download");
  ASSERT_EQ(tar.status, 200);
  EXPECT_EQ(tar.body.substr(0, id.size()), id) << "the first member is under the run's name";
  EXPECT_EQ(tar.body.substr(257, 5), "ustar");
  EXPECT_EQ(tar.body.size() % 512, 0U);
  // Nothing was recorded: control refuses to save, and the store gets nothing.
  const Http save = console_.send("POST", "/api/control/save_recording", "");
  EXPECT_EQ(save.status, 409) << save.body;
  EXPECT_NE(save.body.find("nothing_recorded"), std::string::npos) << save.body;
}

}  // namespace
}  // namespace fsae::op::test
