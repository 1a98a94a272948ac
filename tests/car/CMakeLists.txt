# tests/car: the composition layer. Each adapter alone, the cycle's modes, refusals, gate,
# manual staleness, determinism and heap calls (unit), and the cycle driving the simulated car
# (integration). SimDrive and SimCycle, the in-process simulated car, also serve the benchmarks.
# The map hand-off across threads is the one test the TSan build compiles here.
fsae_test(car_map_handoff_tests
  SOURCES map_handoff_test.cpp cycle_harness.cpp $<TARGET_OBJECTS:fsae_alloc_guard>
  DEPS fsae::fsae_car_cycle fsae::fsae_rt Threads::Threads
  LABELS integration)
if(FSAE_TSAN)
  return()
endif()

fsae_library(fsae_sim_drive
  SOURCES sim_drive.cpp sim_cycle.cpp
  DEPS fsae::fsae_car_cycle fsae::fsae_car_adapt fsae::fsae_drivers fsae::fsae_sim
       fsae::fsae_safety)

fsae_test(car_adapt_tests
  SOURCES gps_epoch_test.cpp adapt_test.cpp
  DEPS fsae::fsae_car_adapt fsae::fsae_msg_segments
  LABELS unit)

fsae_test(car_cycle_tests
  SOURCES cycle_test.cpp lap_closing_test.cpp cycle_harness.cpp $<TARGET_OBJECTS:fsae_alloc_guard>
  DEPS fsae::fsae_car_cycle fsae::fsae_rt fsae::fsae_safety
  LABELS unit)

fsae_test(car_closed_loop_tests
  SOURCES closed_loop_test.cpp
  DEPS fsae_sim_drive
  LABELS integration TIMEOUT 600)
