# fsae-map: host-side map checking and conversion.
fsae_executable(fsae-map
  SOURCES fsae_map_main.cpp
  DEPS fsae::fsae_control CLI11::CLI11)
