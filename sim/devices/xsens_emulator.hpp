#pragma once
// An Xsens MTi as a pure model: Xbus commands in, replies and MTData/MTData2 out, time
// passed in (protocols.md §2).
//
// Power-up: WakeUp after boot_s; a WakeUpAck within wakeup_window_s keeps it in config state,
// otherwise it starts measuring with its stored configuration (the original car's legacy
// matrix + calibrated output at 100 Hz). Config state answers GoToConfig, ReqDID,
// ReqProductCode, ReqFWRev, SetOutputMode/Settings, SetPeriod, SetOutputSkipFactor,
// SetBaudrate, SetOutputConfiguration (mk4 only; a legacy unit answers Error 4, as Mark III
// devices do), GoToMeasurement, Reset. Anything else gets Error 4.
//
// Sensor frame S: x forward, y left, z up (the car's body frame). The local frame L is NWU or
// NED (legacy, by OutputSettings bit 31) or as each MTData2 data ID asks. Errors: gyro and
// accelerometer white noise (sigma per sample = density * sqrt(rate)) plus a random-walk
// bias; the orientation's heading wanders as a Gauss-Markov process (magnetic disturbance).

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "config/params.hpp"
#include "drivers/xsens/xbus.hpp"
#include "drivers/xsens/xsens_commands.hpp"
#include "drivers/xsens/xsens_messages.hpp"
#include "sim/devices/noise.hpp"
#include "sim/devices/truth_history.hpp"

namespace fsae::sim {

struct XsensImuParams {
  std::string model;  // "legacy" (Mark III, the car's) or "mk4"
  std::int64_t device_id;
  double boot_s;
  double wakeup_window_s;
  double gyro_noise_dps_rthz;
  double gyro_bias_sigma_dps;     // turn-on bias, per axis
  double gyro_bias_walk_dps_rts;  // bias random walk density
  double accel_noise_mps2_rthz;
  double accel_bias_sigma_mps2;
  double accel_bias_walk_mps2_rts;
  double heading_wander_sigma_deg;
  double heading_wander_tau_s;
  double magnetic_inclination_deg;  // Perth: about -66 (field points up in the south)
  double temperature_degc;
};

const config::Section<XsensImuParams>& xsens_imu_section();

struct XsensImuCounters {
  std::uint64_t samples = 0;
  std::uint64_t commands = 0;
  std::uint64_t errors_sent = 0;
  std::uint64_t bad_frames = 0;
};

class XsensEmulator {
 public:
  enum class State : std::uint8_t { off, booting, wakeup, config, measurement };

  XsensEmulator(const XsensImuParams& params, std::uint64_t seed);

  void power_on(std::int64_t now_ns);
  void receive(std::span<const std::uint8_t> bytes, std::int64_t now_ns);
  // Appends replies, the WakeUp, and every sample due by now_ns (sampled from truth).
  void poll(std::int64_t now_ns, const TruthHistory& truth, std::string& out);

  [[nodiscard]] State state() const { return state_; }
  [[nodiscard]] double sample_rate_hz() const;
  [[nodiscard]] const XsensImuCounters& counters() const { return counters_; }
  // The heading error added to the orientation now, radians (for tests and the truth log).
  [[nodiscard]] double heading_error_rad() const { return wander_.value(); }
  [[nodiscard]] const std::array<double, 3>& gyro_bias_radps() const { return gyro_bias_; }

 private:
  void handle(std::uint8_t mid, std::span<const std::uint8_t> payload, std::int64_t now_ns);
  void reply(std::uint8_t mid, const std::string& payload = {});
  void error(std::uint8_t code);
  void start_measurement(std::int64_t now_ns);
  void sample(const Truth& t, double dt_s, std::string& out);
  void legacy_payload(std::string& p) const;
  void mtdata2_payload(std::string& p) const;

  XsensImuParams p_;
  Rng rng_;
  State state_ = State::off;
  std::int64_t state_since_ns_ = 0;
  drivers::xsens::XbusFramer framer_;
  std::string replies_;
  // Stored configuration.
  drivers::xsens::LegacyOutputConfig legacy_;
  std::uint16_t period_ticks_ = 1152;
  std::vector<drivers::xsens::OutputRequest> outputs_;
  bool mtdata2_ = false;
  // Measurement.
  std::int64_t next_sample_ns_ = 0;
  std::int64_t last_sample_ns_ = 0;
  std::uint64_t sample_index_ = 0;
  std::array<double, 3> gyro_bias_{}, accel_bias_{};
  GaussMarkov wander_;
  // The current sample's values (sensor frame S, and R_LS for the active local frame).
  std::array<double, 3> gyro_{}, accel_{}, free_accel_enu_{}, mag_{};
  std::array<double, 9> r_enu_s_{};
  XsensImuCounters counters_;
};

}  // namespace fsae::sim
