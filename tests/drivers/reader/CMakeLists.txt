# Reader and writer threads against a pty speaking the low-level link.
fsae_test(reader_integration_tests
  SOURCES lowlevel_reader_test.cpp
  DEPS fsae::fsae_drivers
  LABELS integration)
