# car/app: the fsae-control process. Pure parts (devices.json, ctl words) as unit tests; the
# process tests run fsae-sim and fsae-control as real processes (also under TSan: threads,
# processes and shared memory).
if(NOT FSAE_TSAN)
  fsae_test(car_app_tests
    SOURCES device_endpoints_test.cpp ctl_words_test.cpp ctl_status_test.cpp
    DEPS fsae::fsae_car_app
    LABELS unit)
endif()

fsae_test(car_app_process_tests
  SOURCES car_process_test.cpp
  DEPS fsae::fsae_watchdog_io nlohmann_json::nlohmann_json
  LABELS integration
  TIMEOUT 300)
target_compile_definitions(car_app_process_tests PRIVATE
  FSAE_CONTROL_BINARY="$<TARGET_FILE:fsae-control>" FSAE_SIM_BINARY="$<TARGET_FILE:fsae-sim>"
  FSAE_WATCHDOG_BINARY="$<TARGET_FILE:fsae-watchdog>")
add_dependencies(car_app_process_tests fsae-control fsae-sim fsae-watchdog)
