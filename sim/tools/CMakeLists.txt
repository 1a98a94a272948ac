# sim/tools/: host tools that read the simulator's declared parameters and feed pure parts of
# other layers. Here, not in control/tools, because control/ may not include sim/
# (tests/layering); sim/ sits above control/ and may link both.
fsae_library(fsae_sim_racing
  SOURCES racing_inputs.cpp
  DEPS fsae::fsae_sim fsae::fsae_racing fsae::fsae_control)

# fsae-laptime TRACK [--json]: the minimum-lap-time bound of a scenario's track (issue 17).
fsae_executable(fsae-laptime
  SOURCES fsae_laptime_main.cpp
  DEPS fsae::fsae_sim_racing CLI11::CLI11 nlohmann_json::nlohmann_json)
