# rt/ tests. The alloc guard objects are linked in so heap calls are really counted here.
fsae_test(rt_tests
  SOURCES
    latency_histogram_test.cpp
    cycle_timing_test.cpp
    histogram_file_test.cpp
    rt_log_test.cpp
    alloc_guard_test.cpp
    thread_setup_test.cpp
    $<TARGET_OBJECTS:fsae_alloc_guard>
  DEPS fsae::fsae_rt
  LABELS unit)

fsae_test(rt_integration_tests
  SOURCES
    periodic_loop_test.cpp
    loop_only_job_test.cpp
    fsae_control_cli_test.cpp
    $<TARGET_OBJECTS:fsae_alloc_guard>
  DEPS fsae::fsae_rt fsae::fsae_car_app nlohmann_json::nlohmann_json
  LABELS integration)
target_compile_definitions(rt_integration_tests PRIVATE
  FSAE_CONTROL_BIN="$<TARGET_FILE:fsae-control>")
add_dependencies(rt_integration_tests fsae-control)
add_subdirectory(readiness)
