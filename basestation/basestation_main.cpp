// fsae-basestation: the base-station end of the heartbeat link (design.md §2). Sends signed
// heartbeats at a fixed rate and STOP from the keyboard, a GPIO button or `fsae-basestation
// stop`; shows the car's state, link quality and round-trip time. Normal priority: if this
// process stalls or dies, the car trips on the missing heartbeats.

#include <sodium.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>

#include "basestation/base_controller.hpp"
#include "basestation/base_params.hpp"
#include "basestation/drive_datagram.hpp"
#include "basestation/host_port.hpp"
#include "basestation/joystick_device.hpp"
#include "basestation/key_input.hpp"
#include "basestation/status_line.hpp"
#include "config/cli.hpp"
#include "deploy/notify/notifier.hpp"
#include "drivers/gpio/gpio_params.hpp"
#include "rt/clock.hpp"
#include "safety/link/key_file.hpp"
#include "safety/link/udp_socket.hpp"
#include "safety/link_peers.hpp"

namespace {

using namespace fsae;
namespace gpio = drivers::gpio;

std::atomic<bool> g_signal{false};
extern "C" void on_signal(int) {
  g_signal.store(true);
}

struct Link {
  safety::UdpSocket socket;
  safety::UdpPeer car;
  safety::BaseLink base;
  Link(const basestation::BaseParams& p, const safety::LinkKey& key, std::uint64_t session)
      : socket(p.bind_address, 0), base(key, static_cast<std::uint32_t>(p.car_id), session) {
    car.addr = safety::make_address(p.car_address, p.car_port);
    car.valid = true;
  }
  bool send(basestation::Send what, std::uint16_t flag_bits) {
    std::array<std::uint8_t, safety::kDatagramBytes> b{};
    const std::int64_t now = rt::monotonic_now_ns();
    if (what == basestation::Send::stop) {
      base.stop(now, b);
    } else {
      base.heartbeat(now, flag_bits, b);
    }
    return socket.send_to(car, b);
  }
  void receive() {
    std::array<std::uint8_t, safety::kDatagramBytes + 1> b{};
    safety::UdpPeer from;
    std::size_t len = 0;
    while (socket.try_receive(b, from, len)) {
      (void)base.accept_status(std::span(b.data(), std::min(len, b.size())),
                               rt::monotonic_now_ns());
    }
  }
};

std::uint64_t new_session() {
  std::uint64_t s = 0;
  while (s == 0) randombytes_buf(&s, sizeof s);
  return s;
}

// The joystick and its drive datagrams to fsae-operator, on a socket of their own: they never
// touch the heartbeat link, and a lost joystick only stops them (control's manual staleness
// then brakes the car).
struct Joystick {
  basestation::JoystickDevice device;
  safety::UdpSocket socket;
  safety::UdpPeer to;
  basestation::DriveSender sender;
  std::int64_t period_ns;
  std::int64_t next_send_ns = 0;
  Joystick(const basestation::BaseParams& p, const safety::LinkKey& key)
      : device(p.joystick_device, basestation::joystick_config(p),
               static_cast<std::int64_t>(p.joystick_reopen_s * 1e9)),
        socket(p.bind_address, 0),
        sender(key, new_session()),
        period_ns(static_cast<std::int64_t>(std::llround(1e9 / p.joystick_rate_hz))) {
    const auto at = basestation::parse_host_port("basestation.operator_address", p.operator_address,
                                                 1, "192.168.2.1:47210");
    to.addr = safety::make_address(at.host, at.port);
    to.valid = true;
  }
  void poll(std::int64_t now) {
    device.poll(now);
    if (!device.is_open()) {
      next_send_ns = 0;
      return;
    }
    if (now < next_send_ns) return;
    // On a fixed grid; after a stall, from now rather than a burst.
    next_send_ns = next_send_ns == 0 || now - next_send_ns > period_ns ? now + period_ns
                                                                       : next_send_ns + period_ns;
    const basestation::StickOutput o = device.output();
    basestation::DriveBytes b{};
    sender.make(now, static_cast<float>(o.steering), static_cast<float>(o.throttle),
                static_cast<float>(o.brake), o.deadman_held, b);
    (void)socket.send_to(to, b);
  }
};

std::int64_t period_ns(const basestation::BaseParams& p) {
  return static_cast<std::int64_t>(std::llround(1e9 / p.rate_hz));
}

int run_stop(const basestation::BaseParams& p, const safety::LinkKey& key) {
  Link link(p, key, new_session());
  int sent = 0;
  std::int64_t t = rt::monotonic_now_ns();
  for (int i = 0; i < p.stop_repeats; ++i) {
    if (link.send(basestation::Send::stop, 0)) ++sent;
    t += period_ns(p);
    if (i + 1 < p.stop_repeats) rt::sleep_until_ns_blocking(t);
  }
  std::printf("fsae-basestation: sent %d of %d STOP datagrams to %s:%d\n", sent, p.stop_repeats,
              p.car_address.c_str(), p.car_port);
  return sent > 0 ? 0 : 1;
}

int run_station(const basestation::BaseParams& p, const gpio::GpioParams& gp,
                const safety::LinkKey& key, bool ui_wanted) {
  Link link(p, key, new_session());
  std::unique_ptr<Joystick> joystick;
  if (!p.joystick_device.empty()) {
    safety::LinkKey joystick_key;
    try {
      joystick_key = safety::load_key_file(p.joystick_key_file);
    } catch (const safety::KeyFileError& e) {
      throw std::runtime_error(std::string("basestation.joystick_key_file: ") + e.what());
    }
    joystick = std::make_unique<Joystick>(p, joystick_key);
  }
  std::unique_ptr<gpio::GpioChip> chip;
  gpio::LineHandle button;
  if (!p.stop_line.empty()) {
    const auto specs = gpio::parse_line_specs(gp.lines);
    const auto it = std::find_if(specs.begin(), specs.end(),
                                 [&](const gpio::LineSpec& s) { return s.name == p.stop_line; });
    if (it == specs.end() || it->direction != gpio::Direction::input) {
      throw gpio::GpioError("basestation.stop_line = '" + p.stop_line +
                            "': no such input in drivers.gpio.lines");
    }
    chip = gpio::open_chip(gp);
    button = chip->request(gpio::to_request(*it, gp.consumer));
  }
  const basestation::ControllerConfig cc{period_ns(p),
                                         static_cast<std::int64_t>(p.confirm_timeout_s * 1e9),
                                         static_cast<std::int64_t>(p.reset_pulse_s * 1e9)};
  basestation::BaseController controller(cc);
  basestation::KeyInput keys;
  const bool tty_ui = ui_wanted && keys.is_terminal();
  std::int64_t next_draw = 0;
  std::string last_line;
  int stops_left = -1;  // counting down the STOP datagrams sent before exiting
  std::int64_t t = rt::monotonic_now_ns();
  const std::int64_t poll_ns = 2'000'000;
  // systemd: ready with the link open; pinged from this loop, the one that sends heartbeats.
  const deploy::Notifier notifier = deploy::Notifier::from_environment();
  (void)notifier.send_blocking(deploy::ready_message("sending heartbeats"));
  std::int64_t next_ping_ns = 0;
  while (stops_left != 0) {
    t += poll_ns;
    rt::sleep_until_ns_blocking(t);
    const std::int64_t now = rt::monotonic_now_ns();
    if (notifier.ping_interval_ns() > 0 && now >= next_ping_ns) {
      (void)notifier.send_blocking(deploy::watchdog_message());
      next_ping_ns = now + notifier.ping_interval_ns();
    }
    char c = 0;
    while (keys.try_read(c)) controller.key(c, now);
    if (chip) {
      // An unreadable button counts as pressed.
      if (chip->get(button).value_or(true)) controller.stop();
    }
    if ((g_signal.load() || controller.quit_requested()) && stops_left < 0) {
      controller.stop();
      stops_left = std::max(1, p.stop_repeats);
    }
    const basestation::Send what = controller.poll(now);
    if (what != basestation::Send::nothing) {
      (void)link.send(what, controller.flags(now));
      if (what == basestation::Send::stop && stops_left > 0) --stops_left;
    }
    link.receive();
    if (joystick) joystick->poll(now);
    if (now >= next_draw) {
      next_draw = now + 100'000'000;
      std::string line =
          basestation::status_line(link.base.car(), controller, now, 4 * period_ns(p));
      if (joystick) line += " | " + joystick->device.status();
      if (tty_ui) {
        std::printf("\r\x1b[K%s", line.c_str());
        std::fflush(stdout);
      } else if (ui_wanted && line != last_line) {
        std::printf("%s\n", line.c_str());
        std::fflush(stdout);
      }
      last_line = line;
    }
  }
  if (tty_ui) std::printf("\n");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"fsae-basestation: heartbeats, STOP, GO/arm/reset and the car's status"};
  config::CliOptions config_options;
  config::add_config_options(app, config_options);
  bool no_ui = false;
  app.add_flag("--no-ui", no_ui, "Do not print the status line");
  auto* stop_cmd = app.add_subcommand("stop", "Send STOP datagrams to the car and exit");
  auto* keygen_cmd = app.add_subcommand("keygen", "Write a new random key file (mode 0600)");
  std::string keygen_path;
  keygen_cmd->add_option("file", keygen_path, "Where to write the key")->required();
  app.footer(
      "Keys: space or s = STOP;  G y / N y = GO on / off;  A y / D y = arm permission on / off;\n"
      "      R y = reset;  H y = human-on-board mode on/off;  C y = clear STOP;  Q y = quit\n"
      "      (sends STOP first).");
  CLI11_PARSE(app, argc, argv);

  basestation::BaseParams params{};
  gpio::GpioParams gpio_params{};
  config::Loader loader;
  loader.bind(basestation::base_section(), params);
  loader.bind(gpio::gpio_section(), gpio_params);
  try {
    if (config::apply_config_options(config_options, loader, std::cout)) return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fsae-basestation: %s\n", e.what());
    return 2;
  }
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  try {
    if (!safety::crypto_init()) throw std::runtime_error("libsodium failed to initialise");
    if (*keygen_cmd) {
      safety::generate_key_file(keygen_path);
      std::printf("fsae-basestation: wrote %s\n", keygen_path.c_str());
      return 0;
    }
    const safety::LinkKey key = safety::load_key_file(params.key_file);
    if (*stop_cmd) return run_stop(params, key);
    return run_station(params, gpio_params, key, !no_ui);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fsae-basestation: %s\n", e.what());
    return 1;
  }
}
