#include "tests/operator/operator_rig.hpp"

#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "car/client/control_client.hpp"
#include "car/client/state_json.hpp"
#include "control/map/map_file.hpp"
#include "operator/map_json.hpp"
#include "rt/clock.hpp"
#include "tests/support/control_test_sets.hpp"

namespace fsae::op::test {

using namespace std::chrono_literals;
using safety::test::spawn;
using safety::test::wait_until;

std::string Http::header(const std::string& k) const {
  const auto it = headers.find(k);
  return it == headers.end() ? "" : it->second;
}

namespace {

Http to_http(const httplib::Result& r) {
  Http h;
  if (!r) return h;
  h.status = r->status;
  h.body = r->body;
  h.headers = r->headers;
  return h;
}

httplib::Client client(int port) {
  httplib::Client c("127.0.0.1", port);
  c.set_read_timeout(std::chrono::seconds(30 * kSlow));
  return c;
}

}  // namespace

Http Console::login(const std::string& password) {
  auto c = client(port_);
  const Http h = to_http(c.Post("/api/login", {{"Origin", origin()}},
                                nlohmann::json{{"password", password}}.dump(), "application/json"));
  if (h.status == 200) {
    const std::string set = h.header("Set-Cookie");
    cookie_ = set.substr(0, set.find(';'));
    csrf_ = h.json()["csrf_token"];
  }
  return h;
}

Http Console::get(const std::string& path) const {
  auto c = client(port_);
  httplib::Headers hs;
  if (!cookie_.empty()) hs.emplace("Cookie", cookie_);
  return to_http(c.Get(path.c_str(), hs));
}

Http Console::send(const std::string& method, const std::string& path, const std::string& body,
                   httplib::Headers extra, bool with_csrf, bool with_origin) const {
  auto c = client(port_);
  httplib::Headers hs = std::move(extra);
  if (!cookie_.empty() && !hs.count("Cookie")) hs.emplace("Cookie", cookie_);
  if (with_csrf && !hs.count("X-CSRF-Token")) hs.emplace("X-CSRF-Token", csrf_);
  if (with_origin && !hs.count("Origin")) hs.emplace("Origin", origin());
  if (method == "PUT") return to_http(c.Put(path.c_str(), hs, body, "application/json"));
  return to_http(c.Post(path.c_str(), hs, body, "application/json"));
}

Rig::Rig() {
  tag_ = std::to_string(::getpid());
  dir_ = fs::temp_directory_path() / ("fsae-operator-test-" + tag_);
  fs::remove_all(dir_);
  fs::create_directories(dir_);
  control_shm_ = "/fsae_control_optest_" + tag_;
}

Rig::~Rig() {
  operator_.kill_and_reap();
  control_.signal(SIGTERM);
  if (control_.pid > 0) (void)control_.wait_exit();
  if (sim_.pid > 0) {
    const std::string quit = std::string(FSAE_SIM_BINARY) + " ctl --run-dir '" +
                             (dir_ / "sim").string() + "' quit >/dev/null 2>&1";
    (void)std::system(quit.c_str());
    if (!wait_until([&] { return ::waitpid(sim_.pid, nullptr, WNOHANG) == sim_.pid; },
                    kSlow * 5s)) {
      sim_.kill_and_reap();
    }
  }
  ipc::ShmSegment::remove(control_shm_);
  fs::remove_all(dir_);
}

std::string Rig::log(const std::string& name) const {
  std::stringstream s;
  s << std::ifstream(dir_ / name).rdbuf();
  return s.str();
}

nlohmann::json Rig::car_state() const {
  try {
    car::client::ControlClient c(control_shm_);
    msg::VehicleState s{};
    if (!c.try_read_state(s)) return nullptr;
    return car::client::vehicle_state_json(s, rt::monotonic_now_ns());
  } catch (const std::exception&) {
    return nullptr;
  }
}

void Rig::start_car(const std::string& scenario, CarPriorities priorities,
                    const std::vector<std::string>& extra_sets) {
  sim_ = spawn({FSAE_SIM_BINARY, "--scenario", scenario, "--run-dir", (dir_ / "sim").string(),
                "--lidar-port", "0", "--duration", "600", "--rt-priority", "0", "--set",
                "drivers.gpio.shm_name=/fsae_gpio_optest_" + tag_},
               (dir_ / "sim.log").string());
  if (!wait_until([&] { return fs::exists(dir_ / "sim" / "devices.json"); }, kSlow * 20s)) {
    throw std::runtime_error("fsae-sim did not come up: " + log("sim.log"));
  }
  // This test's segment and runs, no watchdog: as tests/car_app runs the car. Tests run it
  // without RT priorities (beside others, unprivileged); a benchmark keeps the config's.
  std::vector<std::string> args = {FSAE_CONTROL_BINARY,
                                   "--devices",
                                   (dir_ / "sim" / "devices.json").string(),
                                   "--set",
                                   "car.app.control_shm_name=" + control_shm_,
                                   "--set",
                                   "car.app.run_dir_root=" + (dir_ / "runs").string()};
  const std::vector<std::string> sets = fsae::test::control_test_sets(
      priorities == CarPriorities::none ? fsae::test::TestPriorities::none
                                        : fsae::test::TestPriorities::as_configured);
  args.insert(args.end(), sets.begin(), sets.end());
  for (const std::string& s : extra_sets) args.insert(args.end(), {"--set", s});
  control_ = spawn(args, (dir_ / "control.log").string());
  const bool streaming = wait_until(
      [&] {
        const nlohmann::json s = car_state();
        return fsae::test::estimate_ready(s) && fsae::test::every_device_streaming(s);
      },
      kSlow * 40s);
  if (!streaming) throw std::runtime_error("the car did not stream: " + log("control.log"));
}

void Rig::start_operator(const std::vector<std::string>& extra_sets) {
  const std::string pw = (dir_ / "password").string();
  const std::string cmd =
      "echo '" + std::string(kPassword) + "' | " + FSAE_OPERATOR_BINARY + " passwd " + pw;
  if (std::system(cmd.c_str()) != 0) throw std::runtime_error("fsae-operator passwd failed");
  std::vector<std::string> args = {FSAE_OPERATOR_BINARY,
                                   "--set",
                                   "operator.listen=127.0.0.1:0",
                                   "--set",
                                   "operator.password_file=" + pw,
                                   "--set",
                                   "operator.map_dir=" + map_dir().string(),
                                   "--set",
                                   "operator.run_dir_root=" + (dir_ / "runs").string(),
                                   "--set",
                                   "operator.control_shm_name=" + control_shm_,
                                   "--set",
                                   "operator.safety_shm_name=",
                                   "--set",
                                   "operator.command_timeout_s=" + std::to_string(5 * kSlow)};
  for (const auto& s : extra_sets) {
    args.push_back("--set");
    args.push_back(s);
  }
  fs::remove(dir_ / "operator.log");
  operator_ = spawn(args, (dir_ / "operator.log").string());
  const std::string marker = "serving http://127.0.0.1:";
  if (!wait_until([&] { return log("operator.log").find(marker) != std::string::npos; },
                  kSlow * 20s)) {
    throw std::runtime_error("fsae-operator did not come up: " + log("operator.log"));
  }
  const std::string text = log("operator.log");
  port_ = std::stoi(text.substr(text.find(marker) + marker.size()));
}

void read_sse_blocking(
    const Console& console, double seconds,
    const std::function<void(const std::string&, const nlohmann::json&, std::int64_t)>& on_event) {
  httplib::Client client("127.0.0.1", console.port());
  std::string buffer;
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  (void)client.Get("/api/events", {{"Cookie", console.cookie()}},
                   [&](const char* data, std::size_t n) {
                     const std::int64_t arrival_ns = rt::monotonic_now_ns();
                     buffer.append(data, n);
                     std::size_t pos;
                     while ((pos = buffer.find("\n\n")) != std::string::npos) {
                       const std::string event = buffer.substr(0, pos);
                       buffer.erase(0, pos + 2);
                       const std::size_t d = event.find("\ndata: ");
                       if (event.rfind("event: ", 0) != 0 || d == std::string::npos) continue;
                       const auto j = nlohmann::json::parse(event.substr(d + 7), nullptr, false);
                       if (!j.is_discarded()) on_event(event.substr(7, d - 7), j, arrival_ns);
                     }
                     return std::chrono::steady_clock::now() < end;
                   });
}

nlohmann::json example_map_json() {
  auto m = std::make_unique<msg::Map>();
  const auto s = control::map::load_map_file_blocking("config/maps/example-loop.wyp", *m);
  if (!s.ok()) throw std::runtime_error(s.error);
  return nlohmann::json::parse(map_to_json("loop", *m).dump());
}

}  // namespace fsae::op::test
