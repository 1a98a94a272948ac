# basestation/: fsae-basestation, the base-station end of the heartbeat link.
# The decisions (keys, rates, STOP) and the status text are pure; the main does the I/O.
fsae_library(fsae_basestation_core
  SOURCES base_controller.cpp base_params.cpp status_line.cpp
  DEPS fsae::fsae_safety fsae::fsae_config)

fsae_executable(fsae-basestation
  SOURCES basestation_main.cpp key_input.cpp
  DEPS fsae::fsae_basestation_core fsae::fsae_notify fsae::fsae_safety_link fsae::fsae_drivers CLI11::CLI11
    PkgConfig::SODIUM)
