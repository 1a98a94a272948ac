#include "operator/joystick_receiver.hpp"

#include <poll.h>

#include <algorithm>
#include <cmath>

#include "basestation/host_port.hpp"
#include "rt/clock.hpp"
#include "safety/link/key_file.hpp"

namespace fsae::op {
namespace bs = basestation;

namespace {

std::unique_ptr<safety::UdpSocket> bind_listen(const std::string& listen) {
  const bs::HostPort at =
      bs::parse_host_port("operator.joystick_listen", listen, 0, "0.0.0.0:47210");
  try {
    return std::make_unique<safety::UdpSocket>(at.host, at.port);
  } catch (const safety::UdpError& e) {
    throw std::runtime_error("operator.joystick_listen " + listen + ": " + e.what());
  }
}

safety::LinkKey load_key(const std::string& path) {
  if (!safety::crypto_init()) throw std::runtime_error("libsodium failed to initialise");
  try {
    return safety::load_key_file(path);
  } catch (const safety::KeyFileError& e) {
    throw std::runtime_error(std::string("operator.joystick_key_file: ") + e.what());
  }
}

}  // namespace

JoystickReceiver::JoystickReceiver(const OperatorParams& p, CarLink& car)
    : listen_(p.joystick_listen),
      car_(car),
      min_interval_ns_(std::llround(1e9 / p.joystick_max_rate_hz)),
      socket_(bind_listen(p.joystick_listen)),
      rx_(load_key(p.joystick_key_file), std::llround(p.joystick_session_switch_s * 1e9)),
      thread_([this] { run(); }) {}

JoystickReceiver::~JoystickReceiver() {
  stop_.store(true);
  thread_.join();
}

void JoystickReceiver::run() {
  std::optional<bs::DriveDatagram> pending;
  std::int64_t next_forward_ns = 0;
  // One byte more than a datagram, so an oversized one is seen as such.
  std::array<std::uint8_t, bs::kDriveDatagramBytes + 1> buf{};
  while (!stop_.load()) {
    // Wakes for a datagram, for the waiting one's turn, or every 100 ms to see stop_.
    int timeout_ms = 100;
    if (pending) {
      const std::int64_t wait_ns = next_forward_ns - rt::monotonic_now_ns();
      timeout_ms = static_cast<int>(std::clamp<std::int64_t>(wait_ns / 1'000'000 + 1, 0, 100));
    }
    pollfd pfd{socket_->fd(), POLLIN, 0};
    (void)::poll(&pfd, 1, timeout_ms);
    const std::int64_t now_ns = rt::monotonic_now_ns();
    safety::UdpPeer from;
    std::size_t length = 0;
    while (socket_->try_receive(buf, from, length)) {
      bs::DriveDatagram d;
      std::lock_guard lock(mutex_);
      const auto bytes = std::span<const std::uint8_t>(buf.data(), std::min(length, buf.size()));
      if (rx_.accept(bytes, now_ns, d) != bs::DriveResult::fresh) continue;
      if (pending) ++superseded_;
      pending = d;
      last_ = d;
    }
    if (pending && now_ns >= next_forward_ns) {
      next_forward_ns = now_ns + min_interval_ns_;
      forward(*pending);
      pending.reset();
    }
  }
}

void JoystickReceiver::forward(const bs::DriveDatagram& d) {
  const bs::ManualDrive m = bs::manual_drive_of(d);
  // Blocking up to operator.command_timeout_s; datagrams wait in the socket meanwhile.
  const Answer a = car_.manual_drive_blocking(m.steering, m.throttle, m.brake);
  std::lock_guard lock(mutex_);
  if (a.status == 200) {
    ++forwarded_;
  } else if (a.status == 409 && a.body.contains("refusal")) {
    ++control_refused_[a.body["refusal"].get<std::string>()];
  } else {
    ++failed_;
    last_failure_ = a.body.value("error", "");
  }
}

nlohmann::ordered_json JoystickReceiver::json(std::int64_t now_ns) const {
  std::lock_guard lock(mutex_);
  nlohmann::ordered_json refused = nlohmann::ordered_json::object();
  std::uint64_t received = 0;
  for (std::size_t i = 0; i < bs::kDriveResultCount; ++i) {
    const auto r = static_cast<bs::DriveResult>(i);
    received += rx_.count(r);
    if (r != bs::DriveResult::fresh) refused[bs::to_string(r)] = rx_.count(r);
  }
  nlohmann::ordered_json last = nullptr;
  if (last_) {
    last = {{"steering", last_->steering},
            {"throttle", last_->throttle},
            {"brake", last_->brake},
            {"deadman_held", last_->deadman_held},
            {"sequence", last_->sequence}};
  }
  const std::int64_t fresh_ns = rx_.last_fresh_ns();
  return {{"enabled", true},
          {"listen", listen_},
          {"port", socket_->port()},
          {"received", received},
          {"fresh", rx_.count(bs::DriveResult::fresh)},
          {"refused", refused},
          {"forwarded", forwarded_},
          {"superseded", superseded_},
          {"control_refused", control_refused_},
          {"failed", failed_},
          {"last_failure", last_failure_},
          {"last_age_s",
           fresh_ns == 0 ? nlohmann::ordered_json(nullptr)
                         : nlohmann::ordered_json(static_cast<double>(now_ns - fresh_ns) * 1e-9)},
          {"last", last}};
}

}  // namespace fsae::op
