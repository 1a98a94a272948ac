# basestation/: fsae-basestation, the base-station end of the heartbeat link and of the
# joystick's drive datagrams. The decisions (keys, rates, STOP), the status text, the evdev
# normalisation and the drive datagram codec are pure; the main and the device do the I/O.
fsae_library(fsae_basestation_core
  SOURCES base_controller.cpp base_params.cpp status_line.cpp joystick_input.cpp
    drive_datagram.cpp host_port.cpp
  DEPS fsae::fsae_safety fsae::fsae_config
  PRIVATE_DEPS PkgConfig::SODIUM)

fsae_executable(fsae-basestation
  SOURCES basestation_main.cpp key_input.cpp joystick_device.cpp
  DEPS fsae::fsae_basestation_core fsae::fsae_notify fsae::fsae_safety_link fsae::fsae_drivers
    CLI11::CLI11
    PkgConfig::SODIUM)
