// GET /api/joystick (operator/API.md "Joystick"): the base station's joystick as the operator
// receives and forwards it, for the console's Drive page.

#include <httplib.h>

#include "operator/joystick_receiver.hpp"
#include "operator/operator_server.hpp"
#include "rt/clock.hpp"

namespace fsae::op {

void install_joystick_routes(httplib::Server& svr, Context& ctx) {
  svr.Get("/api/joystick", [&ctx](const httplib::Request&, httplib::Response& res) {
    if (!ctx.joystick) return send_json(res, 200, {{"enabled", false}});
    send_json(res, 200, ctx.joystick->json(rt::monotonic_now_ns()));
  });
}

}  // namespace fsae::op
