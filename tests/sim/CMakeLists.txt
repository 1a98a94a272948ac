# sim/ tests: physical sanity of the vehicle, emulator output decoded by our own drivers.
# The models are pure and single-threaded: not built under TSan (tests/CMakeLists.txt).
if(NOT FSAE_TSAN)
  fsae_test(sim_tests
    SOURCES
      vehicle_test.cpp
      gps_emulator_test.cpp
      noise_test.cpp
      lowlevel_firmware_test.cpp
      xsens_emulator_test.cpp
      scenario_test.cpp
      ibeo_emulator_test.cpp
      world_test.cpp
      safety_hardware_test.cpp
      human_driver_test.cpp
      gpsdecode_test.cpp
    DEPS fsae::fsae_sim nlohmann_json::nlohmann_json
    LABELS unit)
endif()

# fsae-sim as a process, read through our drivers over ptys, TCP and the sim GPIO bank.
fsae_test(sim_process_tests
  SOURCES fsae_sim_process_test.cpp
  DEPS fsae::fsae_sim_app fsae::fsae_drivers nlohmann_json::nlohmann_json
  LABELS integration
  TIMEOUT 60)
target_compile_definitions(sim_process_tests PRIVATE FSAE_SIM_BINARY="$<TARGET_FILE:fsae-sim>")
add_dependencies(sim_process_tests fsae-sim)

# Not a test: real-time factor of SimWorld and the cost of one lidar scan (run from the repo root).
if(NOT FSAE_SANITIZED)
  add_executable(sim_bench sim_bench.cpp)
  target_link_libraries(sim_bench PRIVATE fsae::fsae_sim benchmark::benchmark)
  fsae_strict_warnings(sim_bench)
  set_target_properties(sim_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
endif()

# fsae-sim with other real processes: as the safety hardware of fsae-watchdog (read-back,
# fail-safe brake), and twice on one run directory or GPIO bank (refused).
fsae_test(sim_safety_process_tests
  SOURCES sim_safety_process_test.cpp sim_refusal_process_test.cpp
  DEPS fsae::fsae_sim_app fsae::fsae_watchdog_io nlohmann_json::nlohmann_json
  LABELS integration
  TIMEOUT 60)
target_compile_definitions(sim_safety_process_tests PRIVATE
  FSAE_SIM_BINARY="$<TARGET_FILE:fsae-sim>"
  FSAE_WATCHDOG_BINARY="$<TARGET_FILE:fsae-watchdog>"
  FSAE_STANDIN_BINARY="$<TARGET_FILE:safety_control_standin>")
add_dependencies(sim_safety_process_tests fsae-sim fsae-watchdog safety_control_standin)
