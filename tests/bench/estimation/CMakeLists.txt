# The simulated car driven in-process (sim_drive.hpp), shared by the estimation and drive
# benchmarks.
fsae_library(fsae_bench_sim_drive
  SOURCES sim_drive.cpp
  DEPS fsae::fsae_estimation_inputs fsae::fsae_sim)

# fsae-bench-estimation: the estimators on the in-process simulated car (issue 6).
fsae_executable(fsae-bench-estimation
  SOURCES bench_estimation_main.cpp figure_csv.cpp summary.cpp
  DEPS fsae::fsae_bench_sim_drive fsae::fsae_config CLI11::CLI11 nlohmann_json::nlohmann_json)
