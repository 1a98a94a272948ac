# tests/racing/: the lap-time bound (issue 17). Suite names start with "Racing".
# Pure and single-threaded: not built under TSan (tests/CMakeLists.txt).
if(NOT FSAE_TSAN)
  fsae_test(racing_tests
    SOURCES qss_profile_test.cpp racing_line_test.cpp
    DEPS fsae::fsae_sim_racing
    LABELS unit)
endif()
