# car/app: the fsae-control process. Pure parts (devices.json, ctl words) as unit tests; the
# process tests run fsae-sim and fsae-control as real processes (also under TSan: threads,
# processes and shared memory).
if(NOT FSAE_TSAN)
  fsae_test(car_app_tests
    SOURCES device_endpoints_test.cpp ctl_words_test.cpp
    DEPS fsae::fsae_car_app
    LABELS unit)
endif()
