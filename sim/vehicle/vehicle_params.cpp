#include "sim/vehicle/vehicle_params.hpp"

namespace fsae::sim {

const config::Section<VehicleParams>& vehicle_section() {
  using P = VehicleParams;
  using config::real;
  static const config::Section<P> section{
      "sim.vehicle",
      {
          real("kinematic_below_mps", &P::kinematic_below_mps, "m/s", 0.1, 10, 2.0,
               "Below this speed the kinematic model alone is used (slip angles are ill-defined)"),
          real("dynamic_above_mps", &P::dynamic_above_mps, "m/s", 0.2, 20, 4.0,
               "Above this speed the dynamic model alone is used"),
          real("step_s", &P::step_s, "s", 1e-4, 0.01, 0.001, "Fixed integration step"),
      }};
  return section;
}

void bind_vehicle_params(config::Loader& loader, VehicleParams& v) {
  loader.bind(config::vehicle_dynamics_section(), static_cast<config::VehicleDynamics&>(v));
  loader.bind(vehicle_section(), v);
}

}  // namespace fsae::sim
