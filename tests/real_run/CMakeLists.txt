# One real run directory (fsae-sim + fsae-control, about 10 s; real_run.hpp) made once per CTest
# run by RealRun.Make and read by every test that requires the fixture `fsae_real_run`
# (tests/replay, tests/mcap): each of their test processes used to make its own, 6 s each in
# Release and 30 s each under ASan (CI time, issue 16).
add_library(fsae_test_real_run STATIC real_run.cpp)
target_link_libraries(fsae_test_real_run PUBLIC fsae::fsae_msg nlohmann_json::nlohmann_json)
fsae_strict_warnings(fsae_test_real_run)
target_compile_definitions(fsae_test_real_run PRIVATE
  FSAE_CONTROL_BINARY="$<TARGET_FILE:fsae-control>" FSAE_SIM_BINARY="$<TARGET_FILE:fsae-sim>")
add_dependencies(fsae_test_real_run fsae-control fsae-sim)

add_executable(fsae_make_real_run make_real_run_main.cpp)
target_link_libraries(fsae_make_real_run PRIVATE fsae_test_real_run)
fsae_strict_warnings(fsae_make_real_run)
set_target_properties(fsae_make_real_run PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)

set(FSAE_REAL_RUN_DIR ${CMAKE_BINARY_DIR}/real-run)
add_test(NAME RealRun.Make COMMAND fsae_make_real_run ${FSAE_REAL_RUN_DIR}
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME RealRun.Remove COMMAND ${CMAKE_COMMAND} -E rm -rf ${FSAE_REAL_RUN_DIR})
set_tests_properties(RealRun.Make PROPERTIES FIXTURES_SETUP fsae_real_run LABELS integration
  TIMEOUT 300)
set_tests_properties(RealRun.Remove PROPERTIES FIXTURES_CLEANUP fsae_real_run LABELS integration)
# What a test that reads the run passes to fsae_test(... PROPERTIES ...).
set(FSAE_REAL_RUN_PROPERTIES FIXTURES_REQUIRED fsae_real_run ENVIRONMENT
  FSAE_REAL_RUN=${FSAE_REAL_RUN_DIR} PARENT_SCOPE)
