# safety/: the supervisor state machine, its parameters and the heartbeat link codec (issue 5).
# Pure: no socket, clock, GPIO, shared-memory or file access; time is an argument.
fsae_library(fsae_safety
  SOURCES
    trip_reason.cpp
    safety_params.cpp
    supervisor.cpp
    heartbeat_wire.cpp
    link_receiver.cpp
    link_peers.cpp
  DEPS fsae::fsae_config
  PRIVATE_DEPS PkgConfig::SODIUM)

add_subdirectory(link)
add_subdirectory(watchdog)
