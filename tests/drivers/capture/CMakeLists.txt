fsae_test(capture_tests
  SOURCES capture_format_test.cpp
  DEPS fsae::fsae_drivers
  LABELS unit)
