# The RT readiness check: on fixture trees (unit, single-threaded: not in the TSan build) and
# fsae-rtcheck / fsae-control as processes (integration).
if(NOT FSAE_TSAN)
  fsae_test(readiness_tests
    SOURCES readiness_fixture_test.cpp readiness_limits_test.cpp
    DEPS fsae::fsae_rt_readiness nlohmann_json::nlohmann_json
    LABELS unit)
  target_compile_definitions(readiness_tests PRIVATE
    FSAE_READINESS_FIXTURES="${CMAKE_CURRENT_SOURCE_DIR}/fixtures")
endif()

fsae_test(rtcheck_process_tests
  SOURCES rtcheck_process_test.cpp
  DEPS nlohmann_json::nlohmann_json
  LABELS integration)
target_compile_definitions(rtcheck_process_tests PRIVATE
  FSAE_READINESS_FIXTURES="${CMAKE_CURRENT_SOURCE_DIR}/fixtures"
  FSAE_RTCHECK_BIN="$<TARGET_FILE:fsae-rtcheck>"
  FSAE_CONTROL_BIN="$<TARGET_FILE:fsae-control>")
add_dependencies(rtcheck_process_tests fsae-rtcheck fsae-control)
target_include_directories(rtcheck_process_tests PRIVATE ${PROJECT_SOURCE_DIR})
