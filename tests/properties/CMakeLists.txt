# Shared property suites (issue 16): one contract each, every parser / machine / shared-memory
# record an instance of it. Pure and single-threaded, so not in the TSan build
# (tests/CMakeLists.txt); the alloc guard objects make heap calls countable.
fsae_test(props_parser_tests
  SOURCES parser_contract_test.cpp $<TARGET_OBJECTS:fsae_alloc_guard>
  DEPS fsae::fsae_drivers_parsers fsae::fsae_rt
  LABELS unit)

# The default-deny contract over the safety supervisor and control's supervision (pure).
fsae_test(props_machine_tests
  SOURCES machine_contract_test.cpp
  DEPS fsae::fsae_safety fsae::fsae_control fsae::fsae_car_adapt
  LABELS unit)

# The same contract over the watchdog's control probe, through the real Watchdog::cycle on
# loopback UDP, the simulated GPIO bank and the real segment: integration (sockets, shm).
fsae_test(props_watchdog_tests
  SOURCES watchdog_contract_test.cpp
  DEPS fsae::fsae_watchdog_io PkgConfig::SODIUM
  LABELS integration
  TIMEOUT 60)
