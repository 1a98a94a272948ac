# safety/watchdog/: the fsae-watchdog process: its I/O adapters (shared memory, GPIO, process
# probe; the link's socket and key file from safety/link) around the pure safety/ logic, and
# the thin main.
fsae_library(fsae_watchdog_io
  SOURCES
    process_probe.cpp
    watchdog_params.cpp
    watchdog.cpp
    watchdog_loop.cpp
  DEPS fsae::fsae_safety fsae::fsae_safety_link fsae::fsae_msg_segments fsae::fsae_drivers fsae::fsae_ipc fsae::fsae_rt
  PRIVATE_DEPS PkgConfig::SODIUM)

fsae_executable(fsae-watchdog
  SOURCES watchdog_main.cpp $<TARGET_OBJECTS:fsae_alloc_guard>
  DEPS fsae::fsae_watchdog_io fsae::fsae_notify CLI11::CLI11 spdlog::spdlog PkgConfig::SODIUM)
