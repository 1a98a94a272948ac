# The drivers' messages into the filters' inputs: its own library, so that fsae_estimation
# itself stays free of driver headers (style.md §1).
fsae_library(fsae_estimation_inputs
  SOURCES gps_fix_assembler.cpp sensor_adapters.cpp
  DEPS fsae::fsae_estimation fsae::fsae_drivers)
