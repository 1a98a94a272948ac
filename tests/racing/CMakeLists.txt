# tests/racing/: the lap-time bound (issue 17). Suite names start with "Racing".
# Single-threaded, no shared memory: not built under TSan (tests/CMakeLists.txt).
if(FSAE_TSAN)
  return()
endif()

fsae_test(racing_tests
  SOURCES qss_profile_test.cpp racing_line_test.cpp map_line_test.cpp
  DEPS fsae::fsae_sim_racing
  LABELS unit)

# The bound driven open-loop in the simulator's VehicleModel (one lap per committed track).
fsae_test(racing_sim_tests
  SOURCES bound_drive_test.cpp line_follower.cpp
  DEPS fsae::fsae_sim_racing
  LABELS integration)

# fsae-laptime as a process.
fsae_test(racing_cli_tests
  SOURCES laptime_cli_test.cpp
  DEPS nlohmann_json::nlohmann_json
  LABELS integration)
target_include_directories(racing_cli_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(racing_cli_tests PRIVATE FSAE_LAPTIME_BIN="$<TARGET_FILE:fsae-laptime>")
add_dependencies(racing_cli_tests fsae-laptime)
