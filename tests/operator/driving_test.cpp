// The car never depends on the operator (issue 14 §1), on the whole car as tests/mission runs
// it (fsae-sim, fsae-watchdog, fsae-control, fsae-basestation; CarRig arms it and gives GO):
// a lap recorded from the console and saved into the store; a map saved and loaded through
// fsae-operator, an autonomous run started from it, then
// fsae-operator killed mid-run: the simulated car keeps driving and stops at the map's end.
// Then manual driving from a restarted operator, killed mid-drive: its last command goes stale
// and control brakes the car to rest. The simulator's truth says what the car did.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <thread>

#include "tests/operator/whole_car.hpp"

namespace fsae::op::test {
namespace {

using namespace std::chrono_literals;
using safety::test::wait_until;

// An open straight up the paper loop's west straight, from just ahead of the start (0, -30)
// heading north: the car drives 45 m and stops at the last waypoint.
nlohmann::json straight_map() {
  nlohmann::json wps = nlohmann::json::array();
  for (int n = -20; n <= 25; n += 5) wps.push_back({{"east_m", 0}, {"north_m", n}});
  return {{"closed", false},
          {"datum", {{"lat_deg", -31.980569}, {"lon_deg", 115.817807}, {"alt_m", 20.0}}},
          {"waypoints", wps}};
}

// The autonomous run's log as the Runs page reads it: the route terms real while the car
// followed the straight (null before it set off), within the cycle's own cross-track limit
// (car.cycle.limits.max_cross_track_m = 2 m, or the run would have tripped), and its scans.
void expect_route_terms_logged(const Console& console) {
  const nlohmann::json runs = console.get("/api/runs").json();
  ASSERT_TRUE(runs.is_array() && !runs.empty()) << runs.dump();
  const std::string id = runs[0]["id"];
  const nlohmann::json series = console.get("/api/runs/" + id + "/series").json();
  ASSERT_TRUE(series["cross_track_m"].is_array()) << series.dump().substr(0, 300);
  const nlohmann::json& xt = series["cross_track_m"];
  const nlohmann::json& he = series["heading_error_rad"];
  ASSERT_EQ(xt.size(), he.size());
  std::size_t following = 0;
  double worst_m = 0;
  for (std::size_t i = 0; i < xt.size(); ++i) {
    EXPECT_EQ(xt[i].is_null(), he[i].is_null()) << "cycle " << i;
    if (xt[i].is_null()) continue;
    ++following;
    worst_m = std::max(worst_m, std::fabs(xt[i].get<double>()));
    EXPECT_LT(std::fabs(he[i].get<double>()), 1.6) << "cycle " << i;  // within ~90 degrees
  }
  EXPECT_TRUE(xt[0].is_null()) << "the run starts standing, no route followed";
  // 45 m at the paper loop's speeds takes seconds: hundreds of 100 Hz cycles.
  EXPECT_GT(following, 200U);
  EXPECT_LT(worst_m, 2.0);
  std::printf("route terms: %zu of %zu cycles followed the route, worst cross-track %.3f m\n",
              following, xt.size(), worst_m);
  const Http scan = console.get("/api/runs/" + id + "/scans?index=0");
  EXPECT_EQ(scan.status, 200) << scan.body.substr(0, 300);
}

TEST(Driving, ALapRecordedThroughTheConsoleIsSavedIntoTheStore) {
  WholeCar w;
  ASSERT_TRUE(w.car.control_is_whole_job()) << w.car.control_refusal();
  w.op.use_control_shm(w.settings.control_shm);
  ASSERT_NO_THROW(w.op.start_operator(w.operator_sets()));
  Console console(w.op.port());
  ASSERT_EQ(console.login(kPassword).status, 200);
  ASSERT_TRUE(wait_until([&] { return fsae::test::estimate_ready(w.op.car_state()); }, 30s));
  ASSERT_TRUE(w.arm()) << w.car.why() << "\n" << w.car.describe();
  const Http record = console.post("/api/control/mode", {{"mode", "record"}});
  ASSERT_EQ(record.status, 200) << record.body;
  // The simulator's driver drives 25 m of the straight at 3 m/s (waypoints every 5.5 m).
  ASSERT_EQ(w.car.sim_ctl({"driver", "on", "3.0"}).rfind("error", 0), std::string::npos);
  const double north0 = w.car.sim_status().north_m;
  EXPECT_TRUE(wait_until([&] { return w.car.sim_status().north_m > north0 + 25.0; }, 60s))
      << w.car.sim_status().north_m;
  const Http saved = console.send("POST", "/api/control/save_recording", "");
  (void)w.car.sim_ctl({"driver", "off"});
  ASSERT_EQ(saved.status, 200) << saved.body;
  const std::string name = saved.json()["name"];
  EXPECT_EQ(name.rfind("recorded-", 0), 0U) << name;
  const nlohmann::json map = console.get("/api/maps/" + name).json();
  ASSERT_TRUE(map["waypoints"].is_array()) << map.dump();
  EXPECT_GE(map["waypoints"].size(), 3U) << map.dump();
  EXPECT_EQ(console.get("/api/maps").json()[0]["name"], name);
}

TEST(Driving, AKilledOperatorLeavesTheCarDrivingAndStaleManualCommandsBrakeIt) {
  WholeCar w;
  Rig& op = w.op;
  mission::CarRig& car = w.car;
  ASSERT_TRUE(car.control_is_whole_job()) << car.control_refusal();
  op.use_control_shm(w.settings.control_shm);
  const std::vector<std::string> sets = w.operator_sets();
  ASSERT_NO_THROW(op.start_operator(sets));
  Console console(op.port());
  ASSERT_EQ(console.login(kPassword).status, 200);
  ASSERT_EQ(console.send("PUT", "/api/maps/straight", straight_map().dump()).status, 200);
  const Http loaded = console.post("/api/control/load_map", {{"name", "straight"}});
  ASSERT_EQ(loaded.status, 200) << loaded.body;
  ASSERT_TRUE(wait_until([&] { return fsae::test::estimate_ready(op.car_state()); }, 30s));
  ASSERT_TRUE(w.arm()) << car.why() << "\n" << car.describe();
  const nlohmann::json seen = console.get("/api/state").json();
  EXPECT_EQ(seen["watchdog"]["state"], "driving") << seen.dump();
  // The base station's round trip, as its heartbeats report it: measured once it has a reply.
  ASSERT_TRUE(seen["watchdog"]["link_rtt_ms"].is_number()) << seen.dump();
  EXPECT_GT(seen["watchdog"]["link_rtt_ms"].get<double>(), 0.0);
  EXPECT_LT(seen["watchdog"]["link_rtt_ms"].get<double>(), 1000.0);
  const Http go = console.post("/api/control/mode", {{"mode", "autonomous"}});
  ASSERT_EQ(go.status, 200) << go.body;
  ASSERT_TRUE(wait_until([&] { return car.sim_status().speed_mps > 1.0; }, 20s))
      << "the car did not set off: " << op.car_state();

  op.kill_operator();
  std::this_thread::sleep_for(500ms);
  const auto moving = car.sim_status();
  EXPECT_GT(moving.speed_mps, 0.5) << "the car drives on without the operator";
  EXPECT_EQ(op.car_state()["car_mode"], "autonomous");
  // It stops at the map's end by itself and holds there (control's own end of run), the
  // watchdog still permitting (no trip).
  const bool at_rest = wait_until(
      [&] {
        return op.car_state()["control_mode"] == "holding" && car.sim_status().speed_mps < 0.1;
      },
      60s);
  EXPECT_TRUE(at_rest) << op.car_state() << "\n" << car.describe();
  EXPECT_GT(car.sim_status().north_m, moving.north_m) << "it went on up the straight";
  EXPECT_EQ(car.state(), safety::State::driving) << "no trip: the operator is not a safety input";

  // Manual driving from a restarted operator, 20 Hz commands, then the operator killed.
  ASSERT_NO_THROW(op.start_operator(sets));
  console = Console(op.port());
  ASSERT_EQ(console.login(kPassword).status, 200);
  expect_route_terms_logged(console);
  ASSERT_EQ(console.send("POST", "/api/control/stop", "").status, 200);
  const Http manual = console.post("/api/control/mode", {{"mode", "manual"}});
  ASSERT_EQ(manual.status, 200) << manual.body;
  std::atomic<bool> sending{true};
  std::thread sender([&] {
    while (sending.load()) {
      (void)console.post("/api/control/drive", {{"steering", 0}, {"throttle", 0.3}, {"brake", 0}});
      std::this_thread::sleep_for(50ms);
    }
  });
  const bool throttling =
      wait_until([&] { return op.car_state()["throttle"].get<double>() > 0.0; }, 10s);
  EXPECT_TRUE(throttling) << "fresh manual commands drive: " << op.car_state();
  op.kill_operator();
  sending.store(false);
  sender.join();
  // car.cycle.limits.manual_command_max_age_s = 0.25 s: then the hold brake, no throttle.
  const bool braked = wait_until(
      [&] {
        const nlohmann::json s = op.car_state();
        return s["brake"].get<double>() > 0.0 && s["throttle"].get<double>() == 0.0;
      },
      5s);
  EXPECT_TRUE(braked) << "a stale manual command brakes: " << op.car_state();
  EXPECT_TRUE(wait_until([&] { return car.sim_status().speed_mps < 0.1; }, 20s))
      << "the car comes to rest: " << car.sim_status().speed_mps << " m/s";
  EXPECT_EQ(op.car_state()["car_mode"], "manual");
}

}  // namespace
}  // namespace fsae::op::test
