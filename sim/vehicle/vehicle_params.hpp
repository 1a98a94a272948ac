#pragma once
// The simulated car: the car's figures are [vehicle.dynamics] (config/vehicle_dynamics.hpp) and
// its geometry [vehicle] (config/vehicle_geometry.hpp), both declared once for the car and the
// simulator alike; [sim.vehicle] declares only the model's own choices (where the kinematic
// and dynamic models hand over, the integration step), in vehicle_params.cpp.

#include "config/params.hpp"
#include "config/vehicle_dynamics.hpp"
#include "config/vehicle_geometry.hpp"

namespace fsae::sim {

// The dynamics are the base so the model reads them as its own fields (params.mass_kg).
struct VehicleParams : config::VehicleDynamics {
  // The car's figures start at their declared defaults; whoever builds a VehicleModel from a
  // configured [vehicle.dynamics] sets them (bind_vehicle_params, or the composition).
  VehicleParams() : config::VehicleDynamics(config::default_vehicle_dynamics()) {}

  // From [vehicle], set as above by whoever builds a VehicleModel from a configured [vehicle].
  double wheelbase_m = config::default_vehicle_geometry().wheelbase_m;
  double cg_to_front_m = config::default_vehicle_geometry().cg_to_front_m;
  double kinematic_below_mps = 0;  // pure kinematic model at or below this speed
  double dynamic_above_mps = 0;    // pure dynamic model at or above; linear blend between
  double step_s = 0;               // fixed integration step
};

// [sim.vehicle]; its defaults() carry [vehicle.dynamics]'s defaults too (the constructor).
const config::Section<VehicleParams>& vehicle_section();

// Binds [vehicle.dynamics] and [sim.vehicle] to `v` (which must outlive the loader): what an
// executable that builds the simulated car binds. [vehicle]'s geometry is left to the caller.
void bind_vehicle_params(config::Loader& loader, VehicleParams& v);

}  // namespace fsae::sim
