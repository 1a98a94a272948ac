# Low-level link tests. Suite names start with "LowLevel" so `ctest -R LowLevel` selects them.
fsae_test(lowlevel_tests
  SOURCES encoder_test.cpp parser_test.cpp monitor_test.cpp decoder_test.cpp params_test.cpp
    $<TARGET_OBJECTS:fsae_alloc_guard>
  DEPS fsae::fsae_drivers
  LABELS unit)
