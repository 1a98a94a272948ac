fsae_test(capture_tests
  SOURCES capture_format_test.cpp
  DEPS fsae::fsae_drivers
  LABELS unit)

# fsae-decode run on captures whose header carries (or lacks) the device's set-up.
fsae_test(capture_decode_tests
  SOURCES decode_setup_test.cpp
  DEPS fsae::fsae_drivers
  LABELS integration)
target_compile_definitions(capture_decode_tests PRIVATE
  FSAE_DECODE_BIN="$<TARGET_FILE:fsae-decode>")
add_dependencies(capture_decode_tests fsae-decode)
