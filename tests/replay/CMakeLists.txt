# The run directory and fsae-replay: the parsers' reset(), the capture tee and the run writer's
# cap (unit), and a record/replay round trip through fsae-sim + fsae-control (integration).
if(NOT FSAE_TSAN)
  fsae_test(replay_unit_tests
    SOURCES parser_reset_test.cpp run_writer_test.cpp handoff_test.cpp ../car/cycle_harness.cpp
    DEPS fsae::fsae_car_replay fsae::fsae_car_app fsae::fsae_car_run fsae::fsae_drivers
    LABELS unit)
endif()

fsae_test(replay_process_tests
  SOURCES replay_process_test.cpp
  DEPS fsae::fsae_msg nlohmann_json::nlohmann_json
  LABELS integration
  TIMEOUT 300)
target_compile_definitions(replay_process_tests PRIVATE
  FSAE_CONTROL_BINARY="$<TARGET_FILE:fsae-control>" FSAE_SIM_BINARY="$<TARGET_FILE:fsae-sim>"
  FSAE_REPLAY_BINARY="$<TARGET_FILE:fsae-replay>")
add_dependencies(replay_process_tests fsae-control fsae-sim fsae-replay)
