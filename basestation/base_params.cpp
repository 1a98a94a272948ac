#include "basestation/base_params.hpp"

namespace fsae::basestation {

const config::Section<BaseParams>& base_section() {
  using P = BaseParams;
  static const config::Section<P> section{
      "basestation",
      {
          // The original car's address on the base-station network (original-system.md §2.6).
          config::text("car_address", &P::car_address, "192.168.2.1", {},
                       "IPv4 address of the car's watchdog"),
          config::integer("car_port", &P::car_port, "", 1, 65535, 47100,
                          "UDP port of the car's watchdog (watchdog.port)"),
          config::text("bind_address", &P::bind_address, "0.0.0.0", {},
                       "Local IPv4 address for the heartbeat socket"),
          config::integer("car_id", &P::car_id, "", 1, 2147483647, 1,
                          "Id of the car to supervise (watchdog.car_id)"),
          config::text("key_file", &P::key_file, "/etc/fsae/heartbeat.key", {},
                       "Pre-shared 32-byte heartbeat key (mode 0600)"),
          // Issue 5: 20 Hz; the car trips safety.base_timeout_s (200 ms, 4 periods) after the last
          // one.
          config::real("rate_hz", &P::rate_hz, "Hz", 1.0, 200.0, 20.0,
                       "Heartbeat rate (STOP datagrams repeat at the same rate)"),
          config::real("confirm_timeout_s", &P::confirm_timeout_s, "s", 0.5, 10.0, 3.0,
                       "Time allowed between a command letter and its 'y'"),
          // Long enough for several heartbeats to carry it, so one lost datagram does not
          // swallow the edge the car needs.
          config::real("reset_pulse_s", &P::reset_pulse_s, "s", 0.1, 5.0, 0.5,
                       "How long the reset flag is sent after 'R y'"),
          config::text("stop_line", &P::stop_line, "", {},
                       "[drivers.gpio] input line of a stop button (empty: no button)"),
          config::integer("stop_repeats", &P::stop_repeats, "", 1, 1000, 10,
                          "`fsae-basestation stop`: STOP datagrams sent, one per period"),
      }};
  return section;
}

}  // namespace fsae::basestation
