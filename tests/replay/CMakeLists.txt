# The run directory and fsae-replay: the parsers' reset(), the capture tee and the run writer's
# cap (unit), and a record/replay round trip through fsae-sim + fsae-control (integration).
if(NOT FSAE_TSAN)
  fsae_test(replay_unit_tests
    SOURCES parser_reset_test.cpp run_writer_test.cpp handoff_test.cpp ../car/cycle_harness.cpp
    DEPS fsae::fsae_car_replay fsae::fsae_car_app fsae::fsae_car_run fsae::fsae_drivers
    LABELS unit)
endif()

# The run it replays is the fixture's (tests/real_run).
fsae_test(replay_process_tests
  SOURCES replay_process_test.cpp
  DEPS fsae_test_real_run fsae::fsae_msg nlohmann_json::nlohmann_json
  LABELS integration
  TIMEOUT 300
  PROPERTIES ${FSAE_REAL_RUN_PROPERTIES})
target_compile_definitions(replay_process_tests PRIVATE
  FSAE_REPLAY_BINARY="$<TARGET_FILE:fsae-replay>")
add_dependencies(replay_process_tests fsae-replay)
