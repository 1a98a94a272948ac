# Unit tests of config/: declarations, loading errors, boundaries, round trips and CLI options.
fsae_test(config_tests
  SOURCES
    boundaries_test.cpp
    cli_test.cpp
    declaration_test.cpp
    load_errors_test.cpp
    override_test.cpp
    roundtrip_test.cpp
  DEPS fsae::fsae_config
  LABELS unit)
