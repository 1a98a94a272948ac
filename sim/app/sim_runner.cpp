#include "sim/app/sim_runner.hpp"

#include <cinttypes>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <thread>
#include <vector>

#include "rt/clock.hpp"
#include "rt/periodic_loop.hpp"
#include "rt/thread_setup.hpp"
#include "sim/app/ctl_socket.hpp"
#include "sim/app/pty_device.hpp"
#include "sim/app/run_lock.hpp"
#include "sim/app/tcp_server.hpp"
#include "sim/world/sim_world.hpp"

namespace fsae::sim::app {
namespace {

namespace gpio = drivers::gpio;
constexpr std::int64_t kTickNs = SimWorld::kTickNs;

struct Line {
  std::size_t offset = 0;
  bool active_low = false;
};

Line find_line(const gpio::SimHardware& hw, const std::vector<gpio::LineSpec>& specs,
               const std::string& name) {
  for (std::size_t i = 0; i < specs.size(); ++i) {
    if (specs[i].name != name) continue;
    const std::string& chip_name = specs[i].chip_line_name.empty() ? name : specs[i].chip_line_name;
    const auto offset =
        specs[i].offset >= 0 ? std::optional<std::size_t>(specs[i].offset) : hw.find(chip_name);
    if (offset) return {*offset, specs[i].active_low};
  }
  throw gpio::GpioError("drivers.gpio.lines has no '" + name + "' line, which fsae-sim needs");
}

// The operator's inputs on the car (arm button, pedal switch, dash e-stop).
struct Panel {
  std::int64_t arm_until_ns = 0;  // pressed while now < this
  bool arm_held = false;
  bool pedal = false;
  bool estop = false;
};

double number(const std::vector<std::string>& w, std::size_t i, const char* what) {
  if (i >= w.size()) throw std::invalid_argument(std::string("missing ") + what);
  try {
    std::size_t used = 0;
    const double v = std::stod(w[i], &used);
    if (used != w[i].size() || !std::isfinite(v)) throw std::invalid_argument("");
    return v;
  } catch (const std::exception&) {
    throw std::invalid_argument(std::string(what) + " '" + w[i] + "' is not a number");
  }
}

constexpr const char* kCtlHelp =
    "commands: arm SECONDS | arm down | arm up | pedal on|off | estop press|release | pause | "
    "resume | teleport EAST NORTH HEADING_DEG | gps-outage SECONDS | gps-glitch SECONDS EAST "
    "NORTH | lidar-error ERR1 ERR2 WARN1 WARN2 | lowlevel-fault sensor|driver on|off | "
    "driver on SPEED_MPS | driver off | status | quit";

}  // namespace

int run_simulator_blocking(const RunOptions& o, const std::atomic<bool>& stop) {
  const Scenario scenario = load_scenario(o.scenario, &o.vehicle);
  std::filesystem::create_directories(o.run_dir);
  // Claimed before anything in the directory or the bank is touched (refused with the pid).
  const RunDirLock run_dir_lock(o.run_dir);
  const GpioBankClaim bank_claim(o.gpio.shm_name);
  // A devices.json left by an earlier run must not look like this run being up.
  std::filesystem::remove(o.run_dir / "devices.json");
  SimWorld world(scenario, o.safety, false);
  world.configure_driver(o.driver);

  PtyDevice gps_tty("gps"), imu_tty("imu"), lowlevel_tty("lowlevel");
  TcpServer lidar_server(o.lidar_address, o.lidar_port >= 0 ? o.lidar_port : scenario.lidar.port);
  auto hw = gpio::create_sim_hardware(o.gpio);
  const auto specs = gpio::parse_line_specs(o.gpio.lines);
  const Line trip = find_line(hw, specs, "trip_relay"),
             brake = find_line(hw, specs, "brake_release");
  const Line alarm = find_line(hw, specs, "alarm"), alive = find_line(hw, specs, "alive");
  const Line estop = find_line(hw, specs, "dash_estop"), arm = find_line(hw, specs, "arm_button");
  const Line pedal = find_line(hw, specs, "throttle_switch");
  // The read-back the supervisor checks (issue 13 item 5): what the hardware really did.
  const Line power_sense = find_line(hw, specs, "drive_power_sense"),
             brake_sense = find_line(hw, specs, "brake_sense");
  CtlServer ctl((o.run_dir / "ctl.sock").string());
  const auto truth_path = o.run_dir / "truth.csv";
  std::FILE* truth = std::fopen(truth_path.c_str(), "w");
  if (!truth) throw std::runtime_error("cannot write " + truth_path.string());
  std::fprintf(truth,
               "time_s,east_m,north_m,up_m,lat_deg,lon_deg,heading_deg,vx_mps,vy_mps,"
               "yaw_rate_radps,steer_rad,throttle_frac,brake_frac,drive_power,brake_applied,"
               "ebrake_latched,watchdog_tripped,alarm,paused,human_driver\n");

  // The lidar thread: its own TCP client, its own copy of the recent truth.
  std::mutex truth_mutex;
  TruthHistory shared_truth(300);
  std::mutex inject_mutex;
  std::vector<IbeoRegisters> injections;
  std::atomic<bool> lidar_stop{false};
  std::atomic<bool> lidar_client{false};
  const std::int64_t t0 = rt::monotonic_now_ns() + 50 * kTickNs;
  std::thread lidar_thread([&] {
    TruthHistory local(300);
    std::string out;
    std::uint8_t buf[512];
    IbeoEmulator& lux = world.lidar();
    while (!lidar_stop.load()) {
      rt::sleep_until_ns_blocking(rt::monotonic_now_ns() + 2 * kTickNs);
      const std::int64_t now = rt::monotonic_now_ns() - t0;
      if (now < 0) continue;
      if (lidar_server.poll_accept()) lux.reset_link();
      lidar_client.store(lidar_server.connected());
      for (std::size_t n; (n = lidar_server.read_some(buf)) > 0;) lux.receive({buf, n}, now);
      {
        std::lock_guard lock(inject_mutex);
        for (const auto& r : injections) lux.inject_error_warning(r);
        injections.clear();
      }
      {
        std::lock_guard lock(truth_mutex);
        local = shared_truth;
      }
      out.clear();
      lux.poll(now, local, out);
      lidar_server.send(out);
    }
  });

  nlohmann::json devices = {{"gps_tty", gps_tty.slave_path()},
                            {"imu_tty", imu_tty.slave_path()},
                            {"lowlevel_tty", lowlevel_tty.slave_path()},
                            {"lidar_port", lidar_server.port()},
                            {"gpio_shm", o.gpio.shm_name},
                            {"truth_csv", std::filesystem::absolute(truth_path).string()},
                            {"ctl_socket", std::filesystem::absolute(ctl.path()).string()},
                            {"scenario", scenario.name}};
  {
    const auto tmp = o.run_dir / "devices.json.tmp";
    std::ofstream(tmp) << devices.dump(2) << "\n";
    std::filesystem::rename(tmp, o.run_dir / "devices.json");  // readers never see half a file
  }
  std::printf("fsae-sim: %s running; devices in %s\n", scenario.name.c_str(),
              (o.run_dir / "devices.json").c_str());
  std::fflush(stdout);

  Panel panel;
  bool quit = false;
  rt::LoopAccounting accounting(kTickNs, 20000);
  const auto handler = [&](const std::vector<std::string>& w) -> std::string {
    try {
      if (w.empty()) return std::string("error: empty command; ") + kCtlHelp;
      const std::string& c = w[0];
      const std::int64_t now = world.now_ns();
      if (c == "arm" && w.size() == 2 && (w[1] == "down" || w[1] == "up")) {
        panel.arm_held = w[1] == "down";
        panel.arm_until_ns = 0;
      } else if (c == "arm") {
        const double s = number(w, 1, "arm press duration (s)");
        if (s <= 0 || s > 60) return "error: arm press duration must be in (0, 60] s";
        panel.arm_until_ns = now + static_cast<std::int64_t>(s * 1e9);
      } else if (c == "pedal" && w.size() == 2 && (w[1] == "on" || w[1] == "off")) {
        panel.pedal = w[1] == "on";
      } else if (c == "estop" && w.size() == 2 && (w[1] == "press" || w[1] == "release")) {
        panel.estop = w[1] == "press";
      } else if (c == "pause" || c == "resume") {
        world.set_paused(c == "pause");
      } else if (c == "teleport") {
        const double e = number(w, 1, "east_m"), n = number(w, 2, "north_m");
        world.teleport(e, n, yaw_from_compass_deg(number(w, 3, "heading_deg")));
      } else if (c == "gps-outage") {
        const double s = number(w, 1, "outage duration (s)");
        if (s <= 0 || s > 3600) return "error: outage duration must be in (0, 3600] s";
        world.gps_outage(s);
      } else if (c == "gps-glitch") {
        const double s = number(w, 1, "glitch duration (s)");
        if (s <= 0 || s > 3600) return "error: glitch duration must be in (0, 3600] s";
        world.gps_glitch(s, number(w, 2, "east_m"), number(w, 3, "north_m"));
      } else if (c == "lidar-error") {
        IbeoRegisters r;
        std::uint16_t* regs[4] = {&r.error_1, &r.error_2, &r.warning_1, &r.warning_2};
        for (std::size_t i = 0; i < 4; ++i) {
          const double v = number(w, i + 1, "register");
          if (v < 0 || v > 65535 || v != std::floor(v)) return "error: registers are 0..65535";
          *regs[i] = static_cast<std::uint16_t>(v);
        }
        std::lock_guard lock(inject_mutex);
        injections.push_back(r);
      } else if (c == "lowlevel-fault" && w.size() == 3 && (w[1] == "sensor" || w[1] == "driver") &&
                 (w[2] == "on" || w[2] == "off")) {
        if (w[1] == "sensor") {
          world.lowlevel_sensor_fault(w[2] == "on");
        } else {
          world.lowlevel_driver_fault(w[2] == "on");
        }
      } else if (c == "driver") {
        world.driver_command(w);  // a person takes the wheel, or stops and lets go
      } else if (c == "status") {
        const TruthRow t = world.truth_row();
        nlohmann::json j = {{"time_s", t.time_s},
                            {"east_m", t.east_m},
                            {"north_m", t.north_m},
                            {"heading_deg", t.heading_deg},
                            {"speed_mps", t.vx_mps},
                            {"drive_power", t.drive_power},
                            {"brake_applied", t.brake_applied},
                            {"ebrake_latched", t.ebrake_latched},
                            {"watchdog_tripped", t.watchdog_tripped},
                            {"paused", t.paused},
                            {"driver", to_string(world.human_driver().phase())},
                            {"driver_speed_mps", world.human_driver().target_speed_mps()},
                            {"lidar_client", lidar_client.load()},
                            {"pacing_p99_us", accounting.wake_latency().percentile_us(0.99)}};
        return j.dump();
      } else if (c == "quit") {
        quit = true;
      } else {
        return "error: unknown command '" + c + "'; " + kCtlHelp;
      }
      return "ok";
    } catch (const std::exception& e) {
      return std::string("error: ") + e.what();
    }
  };

  if (o.rt_priority > 0) {
    // After the lidar thread started, so only this loop runs SCHED_FIFO. Failure (no
    // CAP_SYS_NICE) is reported and the run goes on: the pacing report shows the cost.
    rt::RtThreadConfig rt_config;
    rt_config.fifo_priority = o.rt_priority;
    rt_config.lock_memory = false;
    rt_config.hold_cpu_dma_latency = false;
    const auto report = rt::setup_current_thread(rt_config);
    if (!report.all_ok())
      std::fprintf(stderr, "fsae-sim: real-time set-up: %s\n", report.failures().c_str());
  }
  world.power_on(0);
  std::vector<std::uint8_t> buf(4096);
  std::string out;
  std::vector<TruthRow> rows;
  rows.reserve(64);
  const std::int64_t max_cycles =
      o.duration_s > 0 ? static_cast<std::int64_t>(o.duration_s * 1e3) : -1;
  std::atomic<bool> loop_stop{false};
  rt::run_periodic_blocking(accounting, t0, max_cycles, loop_stop, [&](const rt::CycleContext& cx) {
    if (stop.load(std::memory_order_relaxed) || quit) loop_stop.store(true);
    const std::int64_t now = cx.release_ns - t0;
    ctl.poll(handler);
    if (lowlevel_tty.poll_opened()) world.reset_lowlevel();  // opening the USB port resets it
    gps_tty.poll_opened();
    imu_tty.poll_opened();
    const auto feed = [&](PtyDevice& tty, Device d) {
      for (std::size_t n; (n = tty.read_some(buf)) > 0;) world.receive(d, {buf.data(), n});
    };
    feed(gps_tty, Device::gps);
    feed(imu_tty, Device::imu);
    feed(lowlevel_tty, Device::lowlevel);
    const auto logical = [&](const Line& l) {
      const auto st = hw.state(l.offset);
      return st.requested && hw.active(l.offset);  // nobody driving it: inactive (relay open)
    };
    // A brake_release line nobody holds active (dead process, cut wire) keeps the brake on.
    world.set_supervisor_lines(
        {logical(trip), !logical(brake), logical(alarm), hw.level(alive.offset)});
    const auto press = [&](const Line& l, bool pressed) {
      (void)hw.drive(l.offset, l.active_low ? !pressed : pressed);
    };
    press(arm, panel.arm_held || now < panel.arm_until_ns);
    press(pedal, panel.pedal);
    press(estop, panel.estop);
    world.step_to(now);
    press(power_sense, world.safety().drive_power());
    press(brake_sense, world.safety().brake_applied());
    world.take_output(Device::gps, out);
    gps_tty.write(out);
    world.take_output(Device::imu, out);
    imu_tty.write(out);
    world.take_output(Device::lowlevel, out);
    lowlevel_tty.write(out);
    {
      std::lock_guard lock(truth_mutex);
      shared_truth.push(world.truth().latest());
    }
    world.take_truth_rows(rows);
    for (const TruthRow& t : rows) {
      std::fprintf(
          truth,
          "%.3f,%.4f,%.4f,%.4f,%.9f,%.9f,%.3f,%.4f,%.4f,%.5f,%.5f,%.4f,%.4f,%d,%d,%d,%d,%d,%d,%d\n",
          t.time_s, t.east_m, t.north_m, t.up_m, t.lat_deg, t.lon_deg, t.heading_deg, t.vx_mps,
          t.vy_mps, t.yaw_rate_radps, t.steer_rad, t.throttle_frac, t.brake_frac, t.drive_power,
          t.brake_applied, t.ebrake_latched, t.watchdog_tripped, t.alarm, t.paused, t.human_driver);
    }
  });
  lidar_stop.store(true);
  lidar_thread.join();
  std::fclose(truth);
  const auto& lat = accounting.wake_latency();
  char report[256];
  std::snprintf(report, sizeof report,
                "pacing: %" PRId64
                " ticks of 1 ms, wake latency p50 %.0f us, p99 %.0f us, "
                "max %.0f us, %" PRId64 " overruns\n",
                accounting.counters().cycles, lat.percentile_us(0.5), lat.percentile_us(0.99),
                lat.summary().max_us, accounting.counters().overruns);
  std::fputs(report, stdout);
  std::ofstream(o.run_dir / "pacing.txt") << report;
  gpio::SimHardware::remove(o.gpio.shm_name);
  return 0;
}

}  // namespace fsae::sim::app
