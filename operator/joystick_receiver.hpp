#pragma once
// The base station's joystick at fsae-operator (issue 14, Drive): a thread that receives the
// signed drive datagrams on operator.joystick_listen (UDP), refuses garbage, replays and other
// sessions (counted by reason, basestation/drive_datagram.hpp), and forwards each fresh one as
// manual_drive through CarLink, the path of the console's POST /api/control/drive. At most
// operator.joystick_max_rate_hz: datagrams that arrive faster replace the one waiting.
//
// No timer of its own: when datagrams stop, forwarding stops, and control's manual staleness
// (car.cycle.limits.manual_command_max_age_s) brakes the car. Control refuses manual drive
// outside manual mode; those refusals are counted by control's reason.

#include <atomic>
#include <cstdint>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <thread>

#include "basestation/drive_datagram.hpp"
#include "operator/car_link.hpp"
#include "operator/operator_params.hpp"
#include "safety/link/udp_socket.hpp"

namespace fsae::op {

class JoystickReceiver {
 public:
  // Loads operator.joystick_key_file and binds operator.joystick_listen, then starts the
  // thread. Throws std::runtime_error naming the key and what failed.
  JoystickReceiver(const OperatorParams& p, CarLink& car);
  ~JoystickReceiver();
  JoystickReceiver(const JoystickReceiver&) = delete;
  JoystickReceiver& operator=(const JoystickReceiver&) = delete;

  // The GET /api/joystick body (operator/API.md "Joystick").
  [[nodiscard]] nlohmann::ordered_json json(std::int64_t now_ns) const;
  [[nodiscard]] int port() const noexcept { return socket_->port(); }

 private:
  void run();
  void forward(const basestation::DriveDatagram& d);

  std::string listen_;
  CarLink& car_;
  std::int64_t min_interval_ns_;
  std::unique_ptr<safety::UdpSocket> socket_;
  mutable std::mutex mutex_;  // everything below but stop_ and thread_
  basestation::DriveReceiver rx_;
  std::optional<basestation::DriveDatagram> last_;
  std::uint64_t forwarded_ = 0, superseded_ = 0, failed_ = 0;
  std::map<std::string, std::uint64_t> control_refused_;
  std::string last_failure_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace fsae::op
