# tests/basestation: the joystick's pure halves (evdev normalisation and record parsing, the
# drive datagram codec and its receiver's checks), single-threaded and without I/O.
if(NOT FSAE_TSAN)
  fsae_test(basestation_joystick_tests
    SOURCES joystick_input_test.cpp drive_datagram_test.cpp
    DEPS fsae::fsae_basestation_core PkgConfig::SODIUM
    LABELS unit)
endif()
