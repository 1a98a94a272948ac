# fsae-bench-drive: the closed-loop mission on the in-process simulated car (issue 7).
fsae_executable(fsae-bench-drive
  SOURCES bench_drive_main.cpp path_distance.cpp sightings.cpp
  DEPS fsae::fsae_bench_sim_drive fsae::fsae_control fsae::fsae_config CLI11::CLI11
    nlohmann_json::nlohmann_json)
