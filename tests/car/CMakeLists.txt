# tests/car: the composition layer. Each adapter alone, the cycle's modes, refusals, gate,
# manual staleness, determinism and heap calls (unit), and the cycle driving the simulated car
# (integration). SimDrive and SimCycle, the in-process simulated car, also serve the benchmarks.
fsae_library(fsae_sim_drive
  SOURCES sim_drive.cpp sim_cycle.cpp
  DEPS fsae::fsae_car_cycle fsae::fsae_car_adapt fsae::fsae_drivers fsae::fsae_sim
       fsae::fsae_safety)

fsae_test(car_adapt_tests
  SOURCES gps_epoch_test.cpp adapt_test.cpp
  DEPS fsae::fsae_car_adapt fsae::fsae_msg_segments
  LABELS unit)

