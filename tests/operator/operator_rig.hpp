#pragma once
// The real processes for the operator's API tests: fsae-operator (its password set through
// `fsae-operator passwd`, its port read from its "serving" line), and for the car tests fsae-sim
// with fsae-control on this test's own segment, started as tests/car_app starts them. A Console
// is the browser's side: the session cookie, the CSRF token and the Origin it sends.
// Test side: blocking; waits are bounded and scale with sanitized builds.

#include <httplib.h>

#include <chrono>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tests/safety/processes.hpp"
#include "tests/support/car_state_checks.hpp"

namespace fsae::op::test {

namespace fs = std::filesystem;

using fsae::test::kSlow;

inline constexpr const char* kPassword = "correct horse battery";

struct Http {
  int status = -1;  // -1: no answer (connection failed)
  std::string body;
  httplib::Headers headers;
  [[nodiscard]] nlohmann::json json() const { return nlohmann::json::parse(body, nullptr, false); }
  [[nodiscard]] std::string header(const std::string& k) const;
};

class Console {
 public:
  explicit Console(int port) : port_(port) {}
  // POST /api/login; on 200 keeps the cookie and the CSRF token.
  Http login(const std::string& password);
  [[nodiscard]] Http get(const std::string& path) const;
  // POST/PUT with this console's cookie, CSRF token and Origin, unless overridden.
  [[nodiscard]] Http send(const std::string& method, const std::string& path,
                          const std::string& body, httplib::Headers extra = {},
                          bool with_csrf = true, bool with_origin = true) const;
  [[nodiscard]] Http post(const std::string& path, const nlohmann::json& body) const {
    return send("POST", path, body.dump());
  }
  [[nodiscard]] std::string origin() const { return "http://127.0.0.1:" + std::to_string(port_); }
  [[nodiscard]] const std::string& cookie() const { return cookie_; }
  [[nodiscard]] int port() const { return port_; }

 private:
  int port_;
  std::string cookie_, csrf_;
};

// none: no RT priorities, no locked memory (tests, beside others); config: the config's
// (benchmarks that measure the loop as deployed).
enum class CarPriorities { none, config };

// One test's processes, in one temporary directory, stopped and removed by the destructor.
class Rig {
 public:
  Rig();
  ~Rig();
  Rig(const Rig&) = delete;
  Rig& operator=(const Rig&) = delete;

  // fsae-sim on the paper loop (or `scenario`) and fsae-control reading it; waits until every
  // device streams. Throws std::runtime_error with the logs when it does not.
  void start_car(const std::string& scenario = "config/scenarios/paper-loop.toml",
                 CarPriorities priorities = CarPriorities::none,
                 const std::vector<std::string>& extra_sets = {});
  // fsae-operator on a free port with this rig's map store, runs and control segment.
  void start_operator(const std::vector<std::string>& extra_sets = {});
  void kill_operator() { operator_.kill_and_reap(); }
  [[nodiscard]] int port() const { return port_; }
  [[nodiscard]] pid_t operator_pid() const { return operator_.pid; }
  [[nodiscard]] const fs::path& dir() const { return dir_; }
  [[nodiscard]] fs::path map_dir() const { return dir_ / "maps"; }
  [[nodiscard]] const std::string& control_shm() const { return control_shm_; }
  // Another car's segment (tests/mission's CarRig): car_state() and the operator use it.
  void use_control_shm(const std::string& name) { control_shm_ = name; }
  // The car's state from its segment (car/client), null when it has none.
  [[nodiscard]] nlohmann::json car_state() const;
  [[nodiscard]] std::string log(const std::string& name) const;

 private:
  std::string tag_, control_shm_;
  fs::path dir_;
  int port_ = 0;
  safety::test::Child sim_, control_, operator_;
};

// Reads /api/events as `console` for `seconds`, calling on_event(name, data, arrival_ns) for
// each event with a JSON data line (arrival: CLOCK_MONOTONIC when its bytes came in).
void read_sse_blocking(
    const Console& console, double seconds,
    const std::function<void(const std::string&, const nlohmann::json&, std::int64_t)>& on_event);

// A map of the example lap (config/maps/example-loop.wyp) as the API's Map JSON.
[[nodiscard]] nlohmann::json example_map_json();

}  // namespace fsae::op::test
