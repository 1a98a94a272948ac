# fsae-bench-estimation: the estimators on the in-process simulated car (issue 6), ours through
# the control cycle (issue 13; tests/car/sim_cycle.hpp).
fsae_executable(fsae-bench-estimation
  SOURCES bench_estimation_main.cpp figure_csv.cpp summary.cpp
  DEPS fsae_sim_drive fsae::fsae_config CLI11::CLI11 nlohmann_json::nlohmann_json)
