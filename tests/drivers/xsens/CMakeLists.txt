# Xsens parser, builders, configurator and decoder tests. Suite names start with "Xsens" so
# `ctest -R Xsens` selects them; the alloc guard objects make heap calls countable.
fsae_test(xsens_tests
  SOURCES
    xsens_framing_test.cpp
    xsens_legacy_test.cpp
    xsens_mtdata2_test.cpp
    xsens_configurator_test.cpp
    xsens_decoder_test.cpp
    $<TARGET_OBJECTS:fsae_alloc_guard>
  DEPS fsae::fsae_drivers
  LABELS unit)
