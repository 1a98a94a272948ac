# safety/link/: the I/O half of the heartbeat link (the UDP socket and the pre-shared key file),
# shared by both ends: fsae-watchdog on the car and fsae-basestation on the base-station PC. The
# codec and the receiver's checks are pure and live in safety/ itself.
fsae_library(fsae_safety_link
  SOURCES key_file.cpp udp_socket.cpp
  DEPS fsae::fsae_safety
  PRIVATE_DEPS PkgConfig::SODIUM)
