# fsae-bench-drive: the closed-loop mission on the in-process simulated car through the control
# cycle (issues 7 and 13).
fsae_executable(fsae-bench-drive
  SOURCES bench_drive_main.cpp path_distance.cpp race_figures.cpp map_edges.cpp
  DEPS fsae_sim_drive fsae::fsae_sim_racing fsae::fsae_config CLI11::CLI11 nlohmann_json::nlohmann_json)
