// The security rules of operator/API.md, before any route runs: every /api/ path but login
// needs a session (401); every state-changing request needs the session's CSRF token and an
// Origin equal to the served origin (403), so a page on another site cannot drive the car
// through the browser of a logged-in operator; logins are rate-limited per address (429).

#include <httplib.h>

#include "operator/operator_server.hpp"
#include "rt/clock.hpp"

namespace fsae::op {
namespace {

bool state_changing(const std::string& method) {
  return method == "POST" || method == "PUT" || method == "DELETE" || method == "PATCH";
}

// The origin this request was served on: a browser's Origin must equal it exactly.
std::string served_origin(const httplib::Request& req) {
  return "http://" + req.get_header_value("Host");
}

std::string session_token(const httplib::Request& req) {
  return cookie_value(req.get_header_value("Cookie"), "fsae_session");
}

void login(Context& ctx, const httplib::Request& req, httplib::Response& res) {
  const std::int64_t now_ns = rt::monotonic_now_ns();
  {
    std::lock_guard lock(ctx.security_mutex);
    if (const std::int64_t wait_s = ctx.limiter.retry_after_s(req.remote_addr, now_ns);
        wait_s > 0) {
      res.set_header("Retry-After", std::to_string(wait_s));
      return send_error(res, 429,
                        "too many failed logins: try again in " + std::to_string(wait_s) + " s");
    }
  }
  nlohmann::json body;
  if (!parse_json_body(req, res, body)) return;
  const auto it = body.find("password");
  if (it == body.end() || !it->is_string()) {
    return send_error(res, 400, "password: expected a string");
  }
  // Verifying costs ~0.1 s of Argon2 on purpose: outside the lock, so one login stalls nobody.
  if (!verify_password_blocking(ctx.password_hash, it->get<std::string>())) {
    std::lock_guard lock(ctx.security_mutex);
    ctx.limiter.record_failure(req.remote_addr, now_ns);
    return send_error(res, 401, "password: wrong");
  }
  const std::string token = random_token(), csrf = random_token();
  {
    std::lock_guard lock(ctx.security_mutex);
    ctx.sessions.create(token, csrf, now_ns);
  }
  res.set_header("Set-Cookie",
                 "fsae_session=" + token + "; HttpOnly; SameSite=Strict; Path=/; Max-Age=" +
                     std::to_string(static_cast<long>(ctx.params.session_lifetime_s)));
  send_json(res, 200, {{"csrf_token", csrf}});
}

}  // namespace

void install_security(httplib::Server& svr, Context& ctx) {
  svr.set_pre_routing_handler([&ctx](const httplib::Request& req, httplib::Response& res) {
    using H = httplib::Server::HandlerResponse;
    if (req.path.rfind("/api/", 0) != 0 && req.path != "/api") return H::Unhandled;
    const std::string origin = req.get_header_value("Origin");
    if (req.path == "/api/login") {
      // Login needs no session, but a cross-site page must not log the browser in either.
      if (!origin.empty() && origin != served_origin(req)) {
        send_error(res, 403, "Origin: " + origin + " is not this console's");
        return H::Handled;
      }
      return H::Unhandled;
    }
    std::string csrf;
    {
      std::lock_guard lock(ctx.security_mutex);
      const Session* s = ctx.sessions.find(session_token(req), rt::monotonic_now_ns());
      if (s == nullptr) {
        send_error(res, 401, "no session: log in first");
        return H::Handled;
      }
      csrf = s->csrf_token;
    }
    if (state_changing(req.method)) {
      if (origin != served_origin(req)) {
        send_error(res, 403, "Origin: '" + origin + "' is not this console's");
        return H::Handled;
      }
      if (req.get_header_value("X-CSRF-Token") != csrf) {
        send_error(res, 403, "X-CSRF-Token: missing or wrong");
        return H::Handled;
      }
    }
    return H::Unhandled;
  });
  // cpp-httplib answers some refusals itself (413 over max_body_bytes, 404): give them the
  // API's JSON error body; answers that have one keep it.
  svr.set_error_handler(
      httplib::Server::HandlerWithResponse([&ctx](const httplib::Request&, httplib::Response& res) {
        using H = httplib::Server::HandlerResponse;
        if (!res.body.empty()) return H::Unhandled;
        if (res.status == 413) {
          send_error(res, 413,
                     "body: over operator.max_body_bytes (" +
                         std::to_string(ctx.params.max_body_bytes) + " bytes)");
        } else {
          send_error(res, res.status, "no such thing");
        }
        return H::Handled;
      }));
  svr.Post("/api/login",
           [&ctx](const httplib::Request& req, httplib::Response& res) { login(ctx, req, res); });
  svr.Post("/api/logout", [&ctx](const httplib::Request& req, httplib::Response& res) {
    std::lock_guard lock(ctx.security_mutex);
    ctx.sessions.erase(session_token(req));
    res.set_header("Set-Cookie", "fsae_session=; HttpOnly; SameSite=Strict; Path=/; Max-Age=0");
    res.status = 204;
  });
  svr.Get("/api/session", [&ctx](const httplib::Request& req, httplib::Response& res) {
    std::lock_guard lock(ctx.security_mutex);
    const Session* s = ctx.sessions.find(session_token(req), rt::monotonic_now_ns());
    if (s == nullptr) return send_error(res, 401, "no session: log in first");
    send_json(res, 200, {{"csrf_token", s->csrf_token}});
  });
}

}  // namespace fsae::op
