#pragma once
// fsae-operator's HTTP server (cpp-httplib): the static console, the API of operator/API.md and
// the live stream. The routes are installed by the server_*.cpp files, each on one Context:
// security (sessions, CSRF, Origin, login limit), maps, the car (state, events, commands) and
// runs. Blocking; runs on its own threads, never near the car's loop.

#include <atomic>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "control/control_params.hpp"
#include "operator/car_link.hpp"
#include "operator/map_preview.hpp"
#include "operator/map_store.hpp"
#include "operator/operator_params.hpp"
#include "operator/password.hpp"
#include "operator/sessions.hpp"
#include "operator/sse_hub.hpp"

namespace httplib {
class Server;
struct Request;
struct Response;
}  // namespace httplib

namespace fsae::op {

class JoystickReceiver;

struct Context {
  Context(const OperatorParams& p, const control::ControlParams& c,
          const control::racing::RacingConfig& racing, std::string password_hash);
  ~Context();
  OperatorParams params;
  PreviewConfig preview;
  std::string password_hash;
  MapStore store;
  CarLink car;
  SseHub hub;
  std::mutex security_mutex;  // sessions and limiter
  SessionTable sessions;
  LoginLimiter limiter;
  // operator.joystick_listen's receiver, null when it is "". Last: it forwards through `car`.
  std::unique_ptr<JoystickReceiver> joystick;
};

// Helpers the route files share.
void send_json(httplib::Response& res, int status, const nlohmann::ordered_json& body);
void send_error(httplib::Response& res, int status, const std::string& what);
// Parses the body as a JSON object; on failure answers 400 naming what was wrong.
[[nodiscard]] bool parse_json_body(const httplib::Request& req, httplib::Response& res,
                                   nlohmann::json& out);

void install_security(httplib::Server& svr, Context& ctx);
void install_map_routes(httplib::Server& svr, Context& ctx);
void install_car_routes(httplib::Server& svr, Context& ctx);
void install_run_routes(httplib::Server& svr, Context& ctx);
void install_joystick_routes(httplib::Server& svr, Context& ctx);

class OperatorServer {
 public:
  // Throws std::runtime_error naming what failed (the map store, the listen address).
  // `racing` ([control.racing]): how a saved map's racing line is placed, as fsae-map's.
  OperatorServer(const OperatorParams& p, const control::ControlParams& c,
                 const control::racing::RacingConfig& racing, std::string password_hash);
  ~OperatorServer();
  OperatorServer(const OperatorServer&) = delete;
  OperatorServer& operator=(const OperatorServer&) = delete;

  [[nodiscard]] int port() const { return port_; }
  // Serves until stop() (from a signal handler's thread or another thread).
  void serve_blocking();
  void stop();

 private:
  void publish_loop();
  std::unique_ptr<Context> ctx_;
  std::unique_ptr<httplib::Server> svr_;
  int port_ = 0;
  std::atomic<bool> stopping_{false};
  std::thread publisher_;
};

}  // namespace fsae::op
