#include "operator/operator_server.hpp"

#include <httplib.h>
#include <sys/socket.h>

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "operator/joystick_receiver.hpp"
#include "rt/clock.hpp"

namespace fsae::op {

Context::Context(const OperatorParams& p, const control::ControlParams& c,
                 const control::racing::RacingConfig& racing, std::string hash)
    : params(p),
      preview(preview_config(c, racing)),
      password_hash(std::move(hash)),
      store(p.map_dir),
      car(p.control_shm_name, p.safety_shm_name, p.command_timeout_s),
      hub(static_cast<std::size_t>(p.sse_queue_events)),
      sessions(std::llround(p.session_lifetime_s * 1e9)),
      limiter(p.login_max_failures, std::llround(p.login_window_s * 1e9)),
      joystick(p.joystick_listen.empty() ? nullptr : std::make_unique<JoystickReceiver>(p, car)) {}

Context::~Context() = default;

void send_json(httplib::Response& res, int status, const nlohmann::ordered_json& body) {
  res.status = status;
  res.set_content(body.dump(), "application/json");
}

void send_error(httplib::Response& res, int status, const std::string& what) {
  send_json(res, status, {{"error", what}});
}

bool parse_json_body(const httplib::Request& req, httplib::Response& res, nlohmann::json& out) {
  out = nlohmann::json::parse(req.body, nullptr, false);
  if (out.is_discarded()) {
    send_error(res, 400, "body: not valid JSON");
    return false;
  }
  if (!out.is_object()) {
    send_error(res, 400, "body: expected a JSON object");
    return false;
  }
  return true;
}

OperatorServer::OperatorServer(const OperatorParams& p, const control::ControlParams& c,
                               const control::racing::RacingConfig& racing,
                               std::string password_hash)
    : ctx_(std::make_unique<Context>(p, c, racing, std::move(password_hash))),
      svr_(std::make_unique<httplib::Server>()) {
  const auto threads = static_cast<std::size_t>(p.http_threads);
  svr_->new_task_queue = [threads] { return new httplib::ThreadPool(threads); };
  svr_->set_payload_max_length(static_cast<std::size_t>(p.max_body_bytes));
  const auto write_timeout = std::chrono::duration<double>(p.sse_write_timeout_s);
  svr_->set_write_timeout(std::chrono::duration_cast<std::chrono::microseconds>(write_timeout));
  // A bounded send buffer, inherited by every accepted socket: a client that stops reading
  // blocks our writes within seconds (then its queue fills and it is dropped) instead of
  // after the kernel's autotuned megabytes.
  svr_->set_socket_options([](socket_t sock) {
    httplib::default_socket_options(sock);
    const int bytes = 64 * 1024;
    ::setsockopt(sock, SOL_SOCKET, SO_SNDBUF, &bytes, sizeof bytes);
  });
  // An SSE event goes out as a chunk in several small writes: with Nagle on, the last waits
  // for the ACK of the first, which the client delays (40-200 ms on Linux). Measured with
  // fsae-bench-operator, 2 clients, 2026-12-20: state -> event p99 111 ms, max 204 ms before.
  svr_->set_tcp_nodelay(true);
  svr_->set_default_headers({{"X-Content-Type-Options", "nosniff"},
                             {"X-Frame-Options", "DENY"},
                             {"Referrer-Policy", "no-referrer"},
                             {"Cache-Control", "no-store"}});
  if (!svr_->set_mount_point("/", p.web_root)) {
    // The API still serves; the console's page is missing until its assets are built.
    std::fprintf(stderr, "fsae-operator: web_root %s is not a directory: no console pages\n",
                 p.web_root.c_str());
  }
  install_security(*svr_, *ctx_);
  install_map_routes(*svr_, *ctx_);
  install_car_routes(*svr_, *ctx_);
  install_run_routes(*svr_, *ctx_);
  install_joystick_routes(*svr_, *ctx_);
  const ListenAddress at = parse_listen(p.listen);
  if (at.port == 0) {
    port_ = svr_->bind_to_any_port(at.host);
  } else {
    port_ = svr_->bind_to_port(at.host, at.port) ? at.port : -1;
  }
  if (port_ <= 0) throw std::runtime_error("operator.listen " + p.listen + ": cannot bind");
  publisher_ = std::thread([this] { publish_loop(); });
}

OperatorServer::~OperatorServer() {
  stop();
  if (publisher_.joinable()) publisher_.join();
}

void OperatorServer::serve_blocking() {
  svr_->listen_after_bind();
}

void OperatorServer::stop() {
  stopping_.store(true);
  ctx_->hub.close_all();
  svr_->stop();
}

void OperatorServer::publish_loop() {
  using clock = std::chrono::steady_clock;
  const auto period = std::chrono::duration_cast<clock::duration>(
      std::chrono::duration<double>(1.0 / ctx_->params.sse_rate_hz));
  auto next = clock::now();
  std::uint64_t scans_sent = 0;
  while (!stopping_.load()) {
    next += period;
    if (ctx_->hub.has_clients()) {
      const std::int64_t now_ns = rt::monotonic_now_ns();
      const nlohmann::ordered_json state = ctx_->car.state_json(now_ns, nullptr);
      ctx_->hub.publish("event: state\ndata: " + state.dump() + "\n\n");
      // Scans come at the lidar's 12.5 Hz, below the state's rate: each is sent once.
      if (const auto scan = ctx_->car.new_scan_json(scans_sent, now_ns); !scan.is_null()) {
        ctx_->hub.publish("event: scan\ndata: " + scan.dump() + "\n\n");
      }
    }
    std::this_thread::sleep_until(next);
    // After a stall (a suspended laptop) start again from now rather than burst to catch up.
    if (clock::now() > next + 10 * period) next = clock::now();
  }
}

}  // namespace fsae::op
