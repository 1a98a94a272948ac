# safety/ tests. Suite names start with "Safety" so `ctest -R Safety` selects them.
fsae_test(safety_tests
  SOURCES
    supervisor_arming_test.cpp
    supervisor_ready_test.cpp
    supervisor_trip_test.cpp
    supervisor_readback_test.cpp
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
    watchdog_readback_test.cpp
    $<TARGET_OBJECTS:fsae_alloc_guard>
  DEPS fsae::fsae_watchdog_io PkgConfig::SODIUM
  LABELS integration
  TIMEOUT 60)

# The built processes together on loopback (one suite of a few seconds: one case waits the
# 5 s ready delay of the rules).
# The control loop's heartbeat stand-in, a separate program the process tests start.
add_executable(safety_control_standin control_standin.cpp)
target_link_libraries(safety_control_standin PRIVATE fsae::fsae_ipc fsae::fsae_rt)
fsae_strict_warnings(safety_control_standin)
set_target_properties(safety_control_standin PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)

fsae_test(safety_process_tests
  SOURCES process_test.cpp basestation_button_test.cpp
  DEPS fsae::fsae_watchdog_io PkgConfig::SODIUM
  LABELS integration
  TIMEOUT 90)
target_compile_definitions(safety_process_tests PRIVATE
  FSAE_WATCHDOG_BIN="$<TARGET_FILE:fsae-watchdog>"
  FSAE_BASESTATION_BIN="$<TARGET_FILE:fsae-basestation>"
  FSAE_STANDIN_BIN="$<TARGET_FILE:safety_control_standin>"
  FSAE_CONTROL_BIN="$<TARGET_FILE:fsae-control>")
add_dependencies(safety_process_tests fsae-watchdog fsae-basestation safety_control_standin
  fsae-control)
add_subdirectory(fault_inject)
