# tests/racing/: the lap-time bound (issue 17). Suite names start with "Racing".
# Pure and single-threaded: not built under TSan (tests/CMakeLists.txt).
if(NOT FSAE_TSAN)
  fsae_test(racing_tests
    SOURCES qss_profile_test.cpp racing_line_test.cpp
    DEPS fsae::fsae_sim_racing
    LABELS unit)
endif()

# The bound driven open-loop in the simulator's VehicleModel (one lap per committed track).
if(NOT FSAE_TSAN)
  fsae_test(racing_sim_tests
    SOURCES bound_drive_test.cpp line_follower.cpp
    DEPS fsae::fsae_sim_racing
    LABELS integration)
endif()
