# NMEA parser, PMTK builders and decoder tests. The alloc guard objects count heap calls.
fsae_test(nmea_tests
  SOURCES
    nmea_sentence_test.cpp
    nmea_stream_test.cpp
    nmea_pmtk_test.cpp
    nmea_decoder_test.cpp
    nmea_boundary_test.cpp
    $<TARGET_OBJECTS:fsae_alloc_guard>
  DEPS fsae::fsae_drivers
  LABELS unit)

# Replays the QStarz BT-Q818 capture from /work/shared (skipped when the file is absent).
fsae_test(nmea_capture_tests
  SOURCES nmea_capture_test.cpp
  DEPS fsae::fsae_drivers
  LABELS integration)
