#include "control/controllers/longitudinal_ff.hpp"

#include <algorithm>
#include <cmath>

namespace fsae::control::controllers {

const config::Section<LongitudinalFfConfig>& longitudinal_section() {
  using P = LongitudinalFfConfig;
  static const config::Section<P> s{
      "control.longitudinal",
      {// Off by default: on, the whole car's operator test on a short straight ended in
       // fsae-control's emergency (control/README.md); config/race.toml turns it on.
       config::real("feedforward_gain", &P::gain, "", 0, 1.5, 0.0,
                    "Share of the speed profile's planned force fed to throttle and brake "
                    "(0 = the PIDs alone)"),
       config::real("preview_s", &P::preview_s, "s", 0, 1, 0.15,
                    "The planned acceleration is read this far ahead (the brake's lag)"),
       config::real("brake_fade_mps", &P::brake_fade_mps, "m/s", 0.05, 5, 1.0,
                    "Braking feed-forward fades to none this far below the desired speed")}};
  return s;
}

LongitudinalFf longitudinal_feedforward(const LongitudinalFfConfig& c, const racing::CarLimits& car,
                                        double accel_mps2, double speed_mps) noexcept {
  LongitudinalFf out;
  if (!std::isfinite(accel_mps2) || !std::isfinite(speed_mps) || c.gain <= 0.0) return out;
  const double v = std::max(0.0, speed_mps);
  out.force_n = car.mass_kg * accel_mps2 + racing::resistance_force_n(car, v);
  if (out.force_n > 0.0) {
    const double drive_n = racing::drive_force_n(car, v);
    if (drive_n > 0.0) out.throttle = std::clamp(c.gain * out.force_n / drive_n, 0.0, 1.0);
  } else if (car.brake_force_max_n > 0.0) {
    out.brake = std::clamp(-c.gain * out.force_n / car.brake_force_max_n, 0.0, 1.0);
  }
  return out;
}

}  // namespace fsae::control::controllers
