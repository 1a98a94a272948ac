#pragma once
// fsae-operator's side of the shared-memory contract: the control client and the watchdog
// status (car/client), reattached when the segment's state stops ageing (a restarted control
// or watchdog creates a new segment), and control's answers turned into HTTP answers
// (operator/API.md: 200 accepted, 409 refused with control's reason, 503 no car). The car
// never depends on this: it only reads cells and pushes into the command ring.
// Thread-safe; the calls that send block up to the command timeout.

#include <cstdint>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>

#include "car/client/control_client.hpp"

namespace fsae::op {

struct Answer {
  int status = 200;
  nlohmann::ordered_json body;
};

class CarLink {
 public:
  CarLink(std::string control_shm_name, std::string safety_shm_name, double command_timeout_s);

  // The /api/state body: {"vehicle", "watchdog", "control_alive", "age_s"}; vehicle null when
  // no state can be read. `stamp_ns` gets the state's stamp (0 without one).
  [[nodiscard]] nlohmann::ordered_json state_json(std::int64_t now_ns, std::int64_t* stamp_ns);
  [[nodiscard]] bool try_read_state(msg::VehicleState& out, std::int64_t now_ns);
  // The `event: scan` body of API.md when control has stored a scan other than `after`
  // (its `scans` count), else null; `after` is then updated.
  [[nodiscard]] nlohmann::ordered_json new_scan_json(std::uint64_t& after, std::int64_t now_ns);

  [[nodiscard]] Answer command_blocking(const msg::OperatorCommand& c);
  // manual_drive, for the console's POST /api/control/drive and the base station's joystick
  // alike. The caller has checked the ranges (control checks them again).
  [[nodiscard]] Answer manual_drive_blocking(float steering, float throttle, float brake);
  [[nodiscard]] Answer load_map_blocking(const msg::Map& m);

 private:
  [[nodiscard]] std::shared_ptr<car::client::ControlClient> control(std::int64_t now_ns);
  [[nodiscard]] std::shared_ptr<car::client::SafetyClient> safety(std::int64_t now_ns);
  [[nodiscard]] Answer answer(const car::client::CommandOutcome& r) const;

  std::string control_shm_name_, safety_shm_name_;
  double command_timeout_s_;
  std::mutex mutex_;
  std::shared_ptr<car::client::ControlClient> control_;
  std::shared_ptr<car::client::SafetyClient> safety_;
  std::int64_t control_retry_ns_ = 0, safety_retry_ns_ = 0;
  std::unique_ptr<msg::ScanSnapshot> scan_ = std::make_unique<msg::ScanSnapshot>();
};

}  // namespace fsae::op
