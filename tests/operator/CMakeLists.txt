# tests/operator: fsae-operator. Pure parts (sessions, login limit, map JSON, SSE hub, map
# store, preview) as unit tests; the API and its security rules against a real fsae-operator,
# and with a real fsae-control and fsae-sim for the car (integration; also under TSan:
# processes and shared memory).
if(NOT FSAE_TSAN)
  fsae_test(operator_tests
    SOURCES sessions_test.cpp map_json_test.cpp sse_hub_test.cpp map_store_test.cpp
      scan_publish_test.cpp
    DEPS fsae::fsae_operator fsae::fsae_car_app
    LABELS unit)
endif()

fsae_test(operator_process_tests
  SOURCES operator_rig.cpp security_test.cpp maps_api_test.cpp car_api_test.cpp
    control_client_test.cpp joystick_api_test.cpp runs_api_test.cpp
  DEPS fsae::fsae_operator fsae::fsae_control_client fsae::fsae_safety_link
  LABELS integration
  TIMEOUT 300)
target_compile_definitions(operator_process_tests PRIVATE
  FSAE_OPERATOR_BINARY="$<TARGET_FILE:fsae-operator>" FSAE_CONTROL_BINARY="$<TARGET_FILE:fsae-control>"
  FSAE_SIM_BINARY="$<TARGET_FILE:fsae-sim>" FSAE_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
# joystick_api_test.cpp runs fsae-basestation with a FIFO as its joystick.
add_dependencies(operator_process_tests fsae-operator fsae-control fsae-sim fsae-basestation)

# The operator killed while the whole car drives, and driving it from the base station's
# joystick (tests/mission's CarRig: watchdog, base station, arming). Not in sanitizer builds,
# like the mission it borrows its rig from.
if(NOT FSAE_SANITIZED)
  set(_mission ${PROJECT_SOURCE_DIR}/tests/mission)
  fsae_test(operator_driving_tests
    SOURCES driving_test.cpp joystick_test.cpp operator_rig.cpp ${_mission}/car_rig.cpp ${_mission}/run_settings.cpp
      ${_mission}/truth_tail.cpp ${_mission}/brake_watch.cpp ${_mission}/lowlevel_link.cpp
    DEPS fsae::fsae_operator fsae::fsae_control_client fsae::fsae_safety_link fsae::fsae_sim_app
      fsae::fsae_watchdog_io fsae::fsae_msg_segments fsae::fsae_rt fsae::fsae_safety
      tomlplusplus::tomlplusplus Threads::Threads PkgConfig::SODIUM
    LABELS integration
    TIMEOUT 300)
  target_compile_definitions(operator_driving_tests PRIVATE
    FSAE_OPERATOR_BINARY="$<TARGET_FILE:fsae-operator>" FSAE_CONTROL_BINARY="$<TARGET_FILE:fsae-control>"
    FSAE_SIM_BINARY="$<TARGET_FILE:fsae-sim>" FSAE_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
  add_dependencies(operator_driving_tests fsae-operator fsae-control fsae-sim fsae-watchdog
    fsae-basestation)
endif()

# fsae-bench-operator: a benchmark that prints figures (operator CPU, state -> SSE latency).
if(NOT FSAE_SANITIZED)
  fsae_executable(fsae-bench-operator
    SOURCES bench_operator.cpp bench_operator_jitter.cpp operator_rig.cpp
    DEPS fsae::fsae_operator fsae::fsae_control_client fsae::fsae_safety_link fsae::fsae_car_run
         fsae::fsae_rt)
  target_compile_definitions(fsae-bench-operator PRIVATE
    FSAE_OPERATOR_BINARY="$<TARGET_FILE:fsae-operator>" FSAE_CONTROL_BINARY="$<TARGET_FILE:fsae-control>"
    FSAE_SIM_BINARY="$<TARGET_FILE:fsae-sim>")
  add_dependencies(fsae-bench-operator fsae-operator fsae-control fsae-sim)
endif()

# fsae-bench-run-scans RUN_DIR: the lidar scrubber's ms per scan request on a run (prints).
if(NOT FSAE_SANITIZED)
  fsae_executable(fsae-bench-run-scans
    SOURCES bench_run_scans.cpp
    DEPS fsae::fsae_operator)
endif()
