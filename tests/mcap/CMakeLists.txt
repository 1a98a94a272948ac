# fsae-mcap: the writer against our strict reader and the Foxglove messages (unit); a real run
# directory exported, read back and refused when bad (integration); and the independent
# reader, npm @mcap/core under Node, as its own CTest that skips without node or node_modules.
if(NOT FSAE_TSAN)
  fsae_test(mcap_unit_tests
    SOURCES mcap_writer_test.cpp foxglove_json_test.cpp
    DEPS fsae::fsae_mcap
    LABELS unit)
endif()

# fsae-mcap runs one thread: TSan would only re-test fsae-sim and fsae-control (which
# tests/replay and tests/car_app do), so the TSan build leaves this out; ASan+UBSan runs it.
if(NOT FSAE_TSAN)
  fsae_test(mcap_process_tests
    SOURCES mcap_process_test.cpp
    DEPS fsae_test_real_run fsae::fsae_mcap nlohmann_json::nlohmann_json
    LABELS integration
    TIMEOUT 300
    PROPERTIES ${FSAE_REAL_RUN_PROPERTIES})
  target_compile_definitions(mcap_process_tests PRIVATE FSAE_MCAP_BINARY="$<TARGET_FILE:fsae-mcap>")
  add_dependencies(mcap_process_tests fsae-mcap)
endif()

# The independent reader checks the format, not memory or threads: ordinary builds only.
if(NOT FSAE_SANITIZED)
  add_executable(mcap_node_reader_check node_reader_check.cpp)
  target_link_libraries(mcap_node_reader_check PRIVATE fsae_test_real_run fsae::fsae_msg
    nlohmann_json::nlohmann_json)
  fsae_strict_warnings(mcap_node_reader_check)
  set_target_properties(mcap_node_reader_check PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  target_compile_definitions(mcap_node_reader_check PRIVATE
    FSAE_MCAP_BINARY="$<TARGET_FILE:fsae-mcap>")
  add_dependencies(mcap_node_reader_check fsae-mcap)
  add_test(NAME McapNodeReader COMMAND mcap_node_reader_check WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(McapNodeReader PROPERTIES
    LABELS integration SKIP_RETURN_CODE 77 TIMEOUT 300 ${FSAE_REAL_RUN_PROPERTIES})
endif()
