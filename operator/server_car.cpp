// The car's routes (operator/API.md "Live" and "Driving"): the state, the live stream and the
// commands, each sent through fsae-control's command ring and answered by control's reply.
// There is no route that arms or gives GO: that stays with the base station and the
// supervisor.

#include <httplib.h>

#include <chrono>
#include <filesystem>
#include <memory>
#include <thread>

#include "control/map/map_file.hpp"
#include "operator/map_json.hpp"
#include "operator/operator_server.hpp"
#include "operator/runs.hpp"
#include "rt/clock.hpp"

namespace fsae::op {
namespace {

void send_answer(httplib::Response& res, const Answer& a) {
  send_json(res, a.status, a.body);
}

msg::OperatorCommand command(msg::OperatorCommandKind kind) {
  msg::OperatorCommand c{};
  c.kind = static_cast<std::uint8_t>(kind);
  return c;
}

msg::OperatorCommand set_mode(msg::CarMode mode, std::uint16_t laps) {
  msg::OperatorCommand c = command(msg::OperatorCommandKind::set_mode);
  c.mode = static_cast<std::uint8_t>(mode);
  c.laps = laps;
  return c;
}

void mode_route(Context& ctx, const httplib::Request& req, httplib::Response& res) {
  nlohmann::json body;
  if (!parse_json_body(req, res, body)) return;
  const auto mode = body.find("mode");
  if (mode == body.end() || !mode->is_string()) {
    return send_error(res, 400, "mode: expected one of idle, record, autonomous, manual, stopped");
  }
  int found = -1;
  for (std::uint8_t m = 0; m < msg::kCarModeCount; ++m) {
    if (*mode == msg::to_string(static_cast<msg::CarMode>(m))) found = m;
  }
  if (found < 0) {
    return send_error(res, 400,
                      "mode: '" + mode->get<std::string>() +
                          "' is not one of idle, record, autonomous, manual, stopped");
  }
  double laps = 0;
  if (body.contains("laps")) {
    if (const auto s = require_number(body, "laps", 0, 65535, laps); !s.ok()) {
      return send_error(res, 400, s.error);
    }
    if (laps != std::floor(laps)) return send_error(res, 400, "laps: expected a whole number");
  }
  send_answer(res, ctx.car.command_blocking(set_mode(static_cast<msg::CarMode>(found),
                                                     static_cast<std::uint16_t>(laps))));
}

void drive_route(Context& ctx, const httplib::Request& req, httplib::Response& res) {
  nlohmann::json body;
  if (!parse_json_body(req, res, body)) return;
  double steering = 0, throttle = 0, brake = 0;
  for (const auto& [field, lo, out] :
       {std::tuple{"steering", -1.0, &steering}, std::tuple{"throttle", 0.0, &throttle},
        std::tuple{"brake", 0.0, &brake}}) {
    if (const auto s = require_number(body, field, lo, 1.0, *out); !s.ok()) {
      return send_error(res, 400, s.error);
    }
  }
  send_answer(
      res, ctx.car.manual_drive_blocking(static_cast<float>(steering), static_cast<float>(throttle),
                                         static_cast<float>(brake)));
}

// Control saves a recording on its saver thread after it replies: wait for the file, then
// keep it in the store under its own name.
void save_recording_route(Context& ctx, httplib::Response& res) {
  const auto asked = std::filesystem::file_time_type::clock::now() - std::chrono::seconds(1);
  const Answer a = ctx.car.command_blocking(command(msg::OperatorCommandKind::save_recording));
  if (a.status != 200) return send_answer(res, a);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (std::chrono::steady_clock::now() < deadline) {
    if (const auto file = newest_recording_blocking(ctx.params.run_dir_root, asked)) {
      auto m = std::make_unique<msg::Map>();
      if (const auto s = control::map::load_map_file_blocking(*file, *m); !s.ok()) {
        return send_error(res, 409, s.error);
      }
      const std::string name = file->stem().string();
      std::size_t versions = 0;
      if (const auto s = ctx.store.save_blocking(name, *m, versions); !s.ok()) {
        return send_error(res, 409, s.error);
      }
      nlohmann::ordered_json body = a.body;
      body["name"] = name;
      return send_json(res, 200, body);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  send_error(res, 409,
             "control accepted save_recording but wrote no recording under " +
                 ctx.params.run_dir_root + " within 10 s");
}

void events_route(Context& ctx, httplib::Response& res) {
  auto client = ctx.hub.add();
  res.set_header("X-Accel-Buffering", "no");
  res.set_chunked_content_provider(
      "text/event-stream",
      [client](std::size_t, httplib::DataSink& sink) {
        std::string event;
        if (client->pop_blocking(event, 1000)) return sink.write(event.data(), event.size());
        if (!client->open()) return false;  // dropped as too slow, or the server is stopping
        static const std::string kKeepAlive = ": keep-alive\n\n";
        return sink.write(kKeepAlive.data(), kKeepAlive.size());
      },
      [&ctx, client](bool) { ctx.hub.remove(client); });
}

}  // namespace

void install_car_routes(httplib::Server& svr, Context& ctx) {
  svr.Get("/api/state", [&ctx](const httplib::Request&, httplib::Response& res) {
    send_json(res, 200, ctx.car.state_json(rt::monotonic_now_ns(), nullptr));
  });
  svr.Get("/api/status", [&ctx](const httplib::Request&, httplib::Response& res) {
    const SseStats s = ctx.hub.stats();
    std::size_t sessions = 0;
    {
      std::lock_guard lock(ctx.security_mutex);
      sessions = ctx.sessions.size();
    }
    send_json(res, 200,
              {{"sse_clients", s.clients},
               {"sse_dropped", s.dropped},
               {"sse_events", s.events},
               {"sse_rate_hz", ctx.params.sse_rate_hz},
               {"sessions", sessions}});
  });
  svr.Get("/api/events",
          [&ctx](const httplib::Request&, httplib::Response& res) { events_route(ctx, res); });
  svr.Post("/api/control/mode", [&ctx](const httplib::Request& req, httplib::Response& res) {
    mode_route(ctx, req, res);
  });
  svr.Post("/api/control/drive", [&ctx](const httplib::Request& req, httplib::Response& res) {
    drive_route(ctx, req, res);
  });
  svr.Post("/api/control/stop", [&ctx](const httplib::Request&, httplib::Response& res) {
    send_answer(res, ctx.car.command_blocking(set_mode(msg::CarMode::stopped, 0)));
  });
  svr.Post("/api/control/save_recording", [&ctx](const httplib::Request&, httplib::Response& res) {
    save_recording_route(ctx, res);
  });
  svr.Post("/api/control/load_map", [&ctx](const httplib::Request& req, httplib::Response& res) {
    nlohmann::json body;
    if (!parse_json_body(req, res, body)) return;
    const auto name = body.find("name");
    if (name == body.end() || !name->is_string() || !valid_map_name(name->get<std::string>())) {
      return send_error(res, 400, "name: expected a map name of the store");
    }
    if (!ctx.store.exists(*name)) {
      return send_error(res, 404, "name: no map '" + name->get<std::string>() + "' in the store");
    }
    auto m = std::make_unique<msg::Map>();
    if (const auto s = ctx.store.load_blocking(*name, *m); !s.ok()) {
      return send_error(res, 409, s.error);
    }
    send_answer(res, ctx.car.load_map_blocking(*m));
  });
}

}  // namespace fsae::op
