# tests/operator: fsae-operator. Pure parts (sessions, login limit, map JSON, SSE hub, map
# store, preview) as unit tests; the API and its security rules against a real fsae-operator,
# and with a real fsae-control and fsae-sim for the car (integration; also under TSan:
# processes and shared memory).
if(NOT FSAE_TSAN)
  fsae_test(operator_tests
    SOURCES sessions_test.cpp map_json_test.cpp sse_hub_test.cpp map_store_test.cpp
    DEPS fsae::fsae_operator
    LABELS unit)
endif()

fsae_test(operator_process_tests
  SOURCES operator_rig.cpp security_test.cpp maps_api_test.cpp car_api_test.cpp
  DEPS fsae::fsae_operator fsae::fsae_control_client fsae::fsae_safety_link
  LABELS integration
  TIMEOUT 300)
target_compile_definitions(operator_process_tests PRIVATE
  FSAE_OPERATOR_BINARY="$<TARGET_FILE:fsae-operator>" FSAE_CONTROL_BINARY="$<TARGET_FILE:fsae-control>"
  FSAE_SIM_BINARY="$<TARGET_FILE:fsae-sim>")
add_dependencies(operator_process_tests fsae-operator fsae-control fsae-sim)
