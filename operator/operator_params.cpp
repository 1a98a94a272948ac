#include "operator/operator_params.hpp"

#include "basestation/host_port.hpp"

#ifndef FSAE_OPERATOR_WEB_DIST
#define FSAE_OPERATOR_WEB_DIST "operator/web/dist"
#endif

namespace fsae::op {

const config::Section<OperatorParams>& operator_section() {
  using P = OperatorParams;
  using namespace config;
  static const Section<P> section{
      "operator",
      {
          text("listen", &P::listen, "127.0.0.1:8080", {},
               "HOST:PORT the HTTP server binds (loopback by default; port 0 = any, printed)"),
          text("password_file", &P::password_file, "operator-password", {},
               "libsodium crypto_pwhash_str hash, written by `fsae-operator passwd FILE`"),
          text("map_dir", &P::map_dir, "maps", {}, "The map store: one NAME.wyp per map"),
          text("run_dir_root", &P::run_dir_root, "runs", {},
               "fsae-control's car.app.run_dir_root: the run directories shown under Runs"),
          text("web_root", &P::web_root, FSAE_OPERATOR_WEB_DIST, {},
               "The console's built assets (operator/web/dist of the source tree)"),
          real("sse_rate_hz", &P::sse_rate_hz, "Hz", 1, 100, 20,
               "Rate of `event: state` on /api/events (issue 14: >= 20 Hz)"),
          integer("sse_queue_events", &P::sse_queue_events, "", 2, 1000, 40,
                  "Events queued per SSE client before it is dropped as too slow (2 s at 20 Hz)"),
          // Longer than the queue lasts (40 events at 20 Hz: 2 s), so a stalled reader is
          // dropped by its queue, counted, before its write gives up.
          real("sse_write_timeout_s", &P::sse_write_timeout_s, "s", 0.1, 30, 5,
               "A socket write blocked this long ends the response (any HTTP client)"),
          integer("max_body_bytes", &P::max_body_bytes, "B", 1024, 64 << 20, 2 << 20,
                  "Largest request body (a full map as JSON is ~0.5 MB); larger: 413"),
          real("session_lifetime_s", &P::session_lifetime_s, "s", 60, 7 * 86400, 12 * 3600,
               "A session expires this long after login"),
          integer("login_max_failures", &P::login_max_failures, "", 1, 1000, 5,
                  "Failed logins per address within login_window_s before 429"),
          real("login_window_s", &P::login_window_s, "s", 1, 3600, 60,
               "Window of the login rate limit (Retry-After counts to its end)"),
          real("command_timeout_s", &P::command_timeout_s, "s", 0.1, 30, 2,
               "How long a console command waits for control's reply"),
          text("control_shm_name", &P::control_shm_name, "/fsae_control", {},
               "fsae-control's segment (car.app.control_shm_name)"),
          text("safety_shm_name", &P::safety_shm_name, "/fsae_safety", {},
               "The watchdog's segment (watchdog.shm_name); \"\" = none"),
          integer("http_threads", &P::http_threads, "", 4, 256, 32,
                  "HTTP worker threads: each SSE client holds one"),
          text("joystick_listen", &P::joystick_listen, "", {},
               "HOST:PORT (UDP) for the base station's drive datagrams "
               "(basestation.operator_address); \"\" = no joystick"),
          text("joystick_key_file", &P::joystick_key_file, "/etc/fsae/joystick.key", {},
               "The drive datagrams' 32-byte key (basestation.joystick_key_file), mode 0600"),
          // Above the base station's 20 Hz, so every datagram goes through; below what a
          // misbehaving sender could push into control's command ring.
          real("joystick_max_rate_hz", &P::joystick_max_rate_hz, "Hz", 1, 200, 50,
               "Most manual_drive commands forwarded per second from the joystick"),
          // Five datagram periods at 20 Hz: a restarted base station is taken within a second;
          // while one drives, a second one (or a replayed boot) is refused.
          real("joystick_session_switch_s", &P::joystick_session_switch_s, "s", 0.05, 60, 1,
               "Silence of the driving base-station session before another is adopted"),
      }};
  return section;
}

ListenAddress parse_listen(const std::string& listen) {
  const basestation::HostPort a =
      basestation::parse_host_port("operator.listen", listen, 0, "127.0.0.1:8080");
  return {a.host, a.port};
}

}  // namespace fsae::op
