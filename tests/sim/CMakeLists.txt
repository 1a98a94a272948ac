# sim/ tests: physical sanity of the vehicle, emulator output decoded by our own drivers.
fsae_test(sim_tests
  SOURCES
    vehicle_test.cpp
    gps_emulator_test.cpp
    noise_test.cpp
    lowlevel_firmware_test.cpp
    xsens_emulator_test.cpp
    scenario_test.cpp
    ibeo_emulator_test.cpp
    world_test.cpp
  DEPS fsae::fsae_sim
  LABELS unit)
