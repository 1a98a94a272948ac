# IBEO Lux parser tests. The alloc guard objects are linked in so heap calls are really counted.
fsae_test(ibeo_tests
  SOURCES
    ibeo_framing_test.cpp
    ibeo_payload_test.cpp
    ibeo_commands_test.cpp
    ibeo_decoder_test.cpp
    ibeo_alloc_test.cpp
    $<TARGET_OBJECTS:fsae_alloc_guard>
  DEPS fsae::fsae_drivers
  LABELS unit)
