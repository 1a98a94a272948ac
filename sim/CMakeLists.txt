# sim/: vehicle dynamics and device emulators on the real wire protocols (issue 4).
# The library is pure models (time passed in, bytes in and out); sim/app holds the I/O.
# GeographicLib ships only a Find module in Debian's cmake path, so link the library directly.
find_library(FSAE_GEOGRAPHICLIB GeographicLib REQUIRED)
fsae_library(fsae_sim
  SOURCES
    vehicle/vehicle_params.cpp
    vehicle/vehicle_model.cpp
    devices/gps_profile.cpp
    devices/gps_emulator.cpp
    devices/nmea_format.cpp
    devices/lowlevel_firmware.cpp
    devices/xbus_writer.cpp
    devices/xsens_emulator.cpp
    devices/lidar_params.cpp
    devices/lidar_raycast.cpp
    devices/ibeo_emulator.cpp
    scenario/section_table.cpp
    scenario/track.cpp
    scenario/scenario.cpp
    scenario/cone_lines.cpp
    world/safety_hardware.cpp
    world/sim_world.cpp
    world/human_driver.cpp
  DEPS fsae::fsae_config fsae::fsae_drivers tomlplusplus::tomlplusplus ${FSAE_GEOGRAPHICLIB})

# fsae-sim: the I/O shell (ptys, TCP, shared-memory GPIO, control socket) around SimWorld,
# kept out of fsae_sim so the models stay free of file descriptors.
if(NOT FSAE_FUZZ)
  fsae_library(fsae_sim_app
    SOURCES
      app/sim_runner.cpp
      app/pty_device.cpp
      app/tcp_server.cpp
      app/ctl_socket.cpp
      app/run_lock.cpp
    DEPS fsae::fsae_sim fsae::fsae_rt nlohmann_json::nlohmann_json Threads::Threads)
  fsae_executable(fsae-sim SOURCES app/main.cpp DEPS fsae::fsae_sim_app CLI11::CLI11)
endif()

# Host tools on the models (fsae-laptime).
if(NOT FSAE_FUZZ)
  add_subdirectory(tools)
endif()
