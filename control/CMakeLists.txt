# control/: maps, trajectory, PIDs and supervision (issue 7). Pure: no I/O, time passed in,
# except the map files in control/map (host side, *_blocking).
fsae_library(fsae_control
  SOURCES
    map/geo.cpp
    map/map_build.cpp
    map/wyp_format.cpp
    map/geojson.cpp
    map/map_file.cpp
    map/recorder.cpp
    map/edge_sightings.cpp
    map/map_edit.cpp
    trajectory/spline.cpp
    trajectory/progress.cpp
    trajectory/speed_profile.cpp
    trajectory/grip_speed.cpp
    trajectory/reference.cpp
    trajectory/route_curve.cpp
    localisation/landmark_offset.cpp
    controllers/pid.cpp
    controllers/longitudinal_ff.cpp
    controllers/stanley.cpp
    controllers/lqr_lateral.cpp
    controllers/lqr_design.cpp
    supervision/emergency_causes.cpp
    control_params.cpp
    control_step.cpp
  DEPS fsae::fsae_config fsae::fsae_msg fsae::fsae_estimation fsae::fsae_racing Eigen3::Eigen
  PRIVATE_DEPS nlohmann_json::nlohmann_json)

# The lap-time bound's pure library (issue 17), its own target.
add_subdirectory(racing)

# Host-side tools on the library (fsae-map).
add_subdirectory(tools)

