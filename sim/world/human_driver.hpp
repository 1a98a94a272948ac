#pragma once
// A person at the wheel of the simulated car (issue 13 item 4): drives the track's centre line
// at a chosen speed as a human does, with seeded noise (a slow steering wander and a wandering
// speed), so a map can be recorded through the real processes while fsae-control reads the
// GPS and IMU. Pure: the true vehicle state and the time in, the controls out.
//
// While a person is at the wheel SimWorld takes these controls instead of the Arduino's
// actuator targets (the Arduino still runs and answers; every device keeps streaming), and the
// safety hardware still applies on top: no drive power, no propulsion; brake applied, braked.
//
// "driver off" means: the person brakes to a standstill (steering still on the line), then
// lets go, and the Arduino's targets are obeyed again. Near the end of an open track (the aim
// point past it) the person does the same.

#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include "config/params.hpp"
#include "sim/devices/noise.hpp"
#include "sim/scenario/track.hpp"
#include "sim/vehicle/vehicle_model.hpp"

namespace fsae::sim {

struct HumanDriverParams {
  double max_speed_mps;       // the fastest `driver on` accepts
  double look_ahead_s;        // aim point this far ahead at the current speed
  double min_look_ahead_m;    // and never nearer than this
  double steer_wander_rad;    // stationary sigma of the steering wander
  double steer_wander_tau_s;  // its correlation time
  double speed_wander_frac;   // stationary sigma of the speed, as a share of the target
  double speed_wander_tau_s;
  double throttle_per_mps;  // proportional speed control
  double stop_brake_frac;   // brake share used to stop after `driver off`
};
const config::Section<HumanDriverParams>& human_driver_section();

enum class DriverPhase : std::uint8_t { away = 0, driving = 1, stopping = 2 };
[[nodiscard]] const char* to_string(DriverPhase phase) noexcept;

// A parsed `driver ...` control word.
struct DriverCommand {
  bool on = false;
  double speed_mps = 0;  // when on
};
// words = {"driver", "on", SPEED_MPS} or {"driver", "off"}. Throws std::invalid_argument
// naming what was wrong (missing or non-numeric speed, out of (0, max_speed_mps], unknown word).
[[nodiscard]] DriverCommand parse_driver_command(std::span<const std::string> words,
                                                 double max_speed_mps);

class HumanDriver {
 public:
  HumanDriver(const HumanDriverParams& params, std::uint64_t seed);

  // A person takes the wheel and drives at about speed_mps (precondition: in range).
  void take_wheel(double speed_mps);
  // The person brakes to a standstill, then lets go.
  void stop_and_let_go();

  [[nodiscard]] bool at_wheel() const { return phase_ != DriverPhase::away; }
  [[nodiscard]] DriverPhase phase() const { return phase_; }
  [[nodiscard]] double target_speed_mps() const { return target_mps_; }
  // The speed aimed at now, wander included (for logging).
  [[nodiscard]] double wanted_speed_mps() const { return wanted_mps_; }

  // The controls for this instant (precondition: at_wheel(), the track not empty).
  ActuatorInputs step(std::int64_t now_ns, const VehicleState& state, const Track& track,
                      const VehicleParams& vehicle);

 private:
  HumanDriverParams params_;
  Rng rng_;
  GaussMarkov steer_wander_, speed_wander_;
  DriverPhase phase_ = DriverPhase::away;
  double target_mps_ = 0;
  double wanted_mps_ = 0;
  std::optional<std::int64_t> last_ns_;
};

}  // namespace fsae::sim
