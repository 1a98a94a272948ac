# safety/ tests. Suite names start with "Safety" so `ctest -R Safety` selects them.
fsae_test(safety_tests
  SOURCES
    supervisor_arming_test.cpp
    supervisor_ready_test.cpp
    supervisor_trip_test.cpp
    trip_reason_test.cpp
    link_codec_test.cpp
    link_receiver_test.cpp
    link_peers_test.cpp
  DEPS fsae::fsae_safety PkgConfig::SODIUM
  LABELS unit)

fsae_test(safety_basestation_tests
  SOURCES base_controller_test.cpp
  DEPS fsae::fsae_basestation_core
  LABELS unit)

# The watchdog's adapters with real sockets, shared memory and the simulated GPIO bank.
fsae_test(safety_watchdog_tests
  SOURCES
    watchdog_cycle_test.cpp
    watchdog_io_test.cpp
    $<TARGET_OBJECTS:fsae_alloc_guard>
  DEPS fsae::fsae_watchdog_io PkgConfig::SODIUM
  LABELS integration
  TIMEOUT 60)

# The built processes together on loopback (one suite of a few seconds: one case waits the
# 5 s ready delay of the rules).
fsae_test(safety_process_tests
  SOURCES process_test.cpp
  DEPS fsae::fsae_watchdog_io PkgConfig::SODIUM
  LABELS integration
  TIMEOUT 90)
target_compile_definitions(safety_process_tests PRIVATE
  FSAE_WATCHDOG_BIN="$<TARGET_FILE:fsae-watchdog>"
  FSAE_BASESTATION_BIN="$<TARGET_FILE:fsae-basestation>")
add_dependencies(safety_process_tests fsae-watchdog fsae-basestation)
