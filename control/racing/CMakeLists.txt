# control/racing/: the minimum-lap-time bound (issue 17): minimum-curvature line, the
# quasi-steady-state speed profile, the lap time. Pure: no I/O, no sim/ (the car comes in as
# CarLimits; sim/tools/ fills it from [sim.vehicle]).
fsae_library(fsae_racing
  SOURCES
    car_limits.cpp
    corridor.cpp
    box_qp.cpp
    min_curvature.cpp
    qss_profile.cpp
    racing_params.cpp
    lap_bound.cpp
    map_line.cpp
  DEPS fsae::fsae_config fsae::fsae_msg
  PRIVATE_DEPS Eigen3::Eigen)
